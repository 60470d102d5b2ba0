// Design studies from Python (docs/studies.md): planes of the arrangement as parameters, variants, one
// evaluation, sweep points, the optimiser and study files — the engine's study API, nothing recomputed here.
#include <map>
#include <tuple>

#include "common.hpp"

namespace floodline::python {
namespace {

engine::KeepTanks parse_keep(const std::string& keep) {
  if (keep == "fraction") return engine::KeepTanks::fraction;
  if (keep == "volume") return engine::KeepTanks::volume;
  throw InputError("keep", "unknown '" + printable_excerpt(keep) + "'", "give fraction or volume");
}

engine::StudyParameter plane(const std::string& name, engine::PlaneKind kind, double at,
                             std::pair<double, double> range, std::pair<int, int> zones) {
  engine::StudyParameter p;
  p.name = name;
  p.kind = kind;
  p.base_m = at;
  p.lower_m = range.first;
  p.upper_m = range.second;
  p.first_zone = zones.first;
  p.last_zone = zones.second;
  p.where = "parameter '" + name + "'";
  if (!(p.lower_m <= p.base_m && p.base_m <= p.upper_m))
    throw InputError(p.where, "the range must hold the plane's position in the base design",
                     "give range_m = (lower, upper) around it");
  return p;
}

regulations::IndexOptions index_options(int threads) {
  if (threads < 0 || threads > kMaxThreads)
    throw InputError("threads", "must be 0 (every core) to " + std::to_string(kMaxThreads), "");
  regulations::IndexOptions o;
  o.threads = threads;
  return o;
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<engine::StudyParameter>(m, "StudyParameter",
                                     "A plane of the arrangement that a study moves (transverse bulkhead, "
                                     "longitudinal bulkhead, deck), with the range it may move over (m).")
      .def_readonly("name", &engine::StudyParameter::name)
      .def_property_readonly("kind",
                             [](const engine::StudyParameter& p) { return engine::to_string(p.kind); })
      .def_readonly("base_m", &engine::StudyParameter::base_m)
      .def_readonly("lower_m", &engine::StudyParameter::lower_m)
      .def_readonly("upper_m", &engine::StudyParameter::upper_m)
      .def_readonly("first_zone", &engine::StudyParameter::first_zone)
      .def_readonly("last_zone", &engine::StudyParameter::last_zone)
      .def("__repr__", [](const engine::StudyParameter& p) {
        return "StudyParameter(name='" + p.name + "', kind='" + engine::to_string(p.kind) +
               "', base_m=" + py::repr(py::float_(p.base_m)).cast<std::string>() + ", range_m=(" +
               py::repr(py::float_(p.lower_m)).cast<std::string>() + ", " +
               py::repr(py::float_(p.upper_m)).cast<std::string>() + "))";
      });

  m.def(
      "transverse_bulkhead",
      [](const std::string& name, double x_m, std::pair<double, double> range_m) {
        return plane(name, engine::PlaneKind::transverse_bulkhead, x_m, range_m, {0, 0});
      },
      py::arg("name"), py::arg("x_m"), py::arg("range_m"),
      "The transverse bulkhead at x_m (from the AP): moving it moves every compartment face on that plane "
      "and the damage-zone limit there.");
  m.def(
      "longitudinal_bulkhead",
      [](const std::string& name, double y_m, std::pair<double, double> range_m, std::pair<int, int> zones) {
        return plane(name, engine::PlaneKind::longitudinal_bulkhead, y_m, range_m, zones);
      },
      py::arg("name"), py::arg("y_m"), py::arg("range_m"), py::arg("zones") = std::pair<int, int>{0, 0},
      "The longitudinal bulkheads at |y| = y_m, both sides, in damage zones zones[0]..zones[1] (1-based; "
      "(0, 0): the whole ship).");
  m.def(
      "deck",
      [](const std::string& name, double z_m, std::pair<double, double> range_m) {
        return plane(name, engine::PlaneKind::deck, z_m, range_m, {0, 0});
      },
      py::arg("name"), py::arg("z_m"), py::arg("range_m"),
      "The horizontal boundary at z_m (a tank top, a deck).");

  m.attr("Ship").attr("with_planes") = py::cpp_function(
      [](const PyShip& s, const std::vector<engine::StudyParameter>& params, const py::handle& values,
         const std::string& keep) {
        const auto v = doubles(values, "values");
        const engine::KeepTanks k = parse_keep(keep);
        std::shared_ptr<const engine::Ship> variant;
        {
          py::gil_scoped_release release;
          variant = std::make_shared<const engine::Ship>(engine::apply_study(s.get(), params, v, k));
        }
        return PyShip{std::move(variant), s.base, s.base_path};
      },
      py::is_method(m.attr("Ship")), py::arg("parameters"), py::arg("values"), py::arg("keep") = "fraction",
      "A variant with each plane moved to its value (m): compartments on it follow, tank fills are kept as "
      "fractions of capacity (or keep='volume'), damage cases and openings keep naming the same "
      "compartments. "
      "Impossible geometry raises floodline.InputError naming the parameter and value.");

  py::class_<engine::StudyPoint>(m, "_StudyPoint")
      .def_readonly("values", &engine::StudyPoint::values)
      .def_readonly("valid", &engine::StudyPoint::valid)
      .def_readonly("message", &engine::StudyPoint::message)
      .def_property_readonly("status",
                             [](const engine::StudyPoint& p) { return regulations::to_string(p.status); })
      .def_readonly("attained_index", &engine::StudyPoint::attained_index)
      .def_readonly("required_index", &engine::StudyPoint::required_index)
      .def_property_readonly("partial_indices",
                             [](const engine::StudyPoint& p) {
                               py::dict d;
                               d["ds"] = p.partial[0];
                               d["dp"] = p.partial[1];
                               d["dl"] = p.partial[2];
                               return d;
                             })
      .def_property_readonly("partial_floors",
                             [](const engine::StudyPoint& p) {
                               py::dict d;
                               d["ds"] = p.floor[0];
                               d["dp"] = p.floor[1];
                               d["dl"] = p.floor[2];
                               return d;
                             })
      .def_readonly("passes", &engine::StudyPoint::passes)
      .def_readonly("reason", &engine::StudyPoint::reason)
      .def_readonly("evaluations", &engine::StudyPoint::evaluations)
      .def_readonly("evaluations_reused", &engine::StudyPoint::evaluations_reused)
      .def_readonly("seconds", &engine::StudyPoint::seconds);

  m.def(
      "_evaluate",
      [](const PyShip& s, const std::vector<engine::StudyParameter>& params, const py::handle& values,
         const std::string& keep, regulations::FloodingCache* cache, int threads, py::object progress,
         engine::CarvingCache* carvings) {
        const auto v = doubles(values, "values");
        const engine::KeepTanks k = parse_keep(keep);
        regulations::IndexOptions o = index_options(threads);
        ProgressBridge bridge(std::move(progress));
        return run_interruptible(bridge, [&](ProgressCallback cb) {
          o.progress = std::move(cb);
          return engine::evaluate_variant(s.get(), params, v, k, cache, o, carvings);
        });
      },
      py::arg("ship"), py::arg("parameters"), py::arg("values"), py::arg("keep") = "fraction",
      py::arg("cache") = nullptr, py::arg("threads") = 0, py::arg("progress") = py::none(),
      py::arg("carvings") = nullptr);

  // A sweep's carved compartments kept for its other points (engine::CarvingCache): floodline.sweep makes
  // one per call.
  py::class_<engine::CarvingCache>(m, "_CarvingCache").def(py::init<>());

  m.def(
      "_sweep_points",
      [](const std::vector<engine::StudyParameter>& params, std::optional<std::map<std::string, int>> grid,
         std::optional<std::vector<std::map<std::string, double>>> points, int lhs_samples,
         std::uint64_t seed) {
        engine::SweepSpec sw;
        sw.where = "sweep";
        const int given = (grid ? 1 : 0) + (points ? 1 : 0) + (lhs_samples > 0 ? 1 : 0);
        if (given != 1)
          throw InputError("sweep", "give exactly one of grid, points or lhs", "e.g. grid={'bhd78': 9}");
        if (grid) {
          sw.kind = engine::SweepSpec::Kind::grid;
          for (const auto& p : params)  // in the parameters' order, as a study file lists them
            if (auto it = grid->find(p.name); it != grid->end()) sw.grid.emplace_back(it->first, it->second);
          for (const auto& [name, n] : *grid) {
            bool known = false;
            for (const auto& p : params) known |= p.name == name;
            if (!known)
              throw InputError("sweep grid", "no parameter named '" + printable_excerpt(name) + "'",
                               "name one of the study's parameters");
          }
        } else if (points) {
          sw.kind = engine::SweepSpec::Kind::list;
          for (const auto& pt : *points) sw.list.emplace_back(pt.begin(), pt.end());
        } else {
          sw.kind = engine::SweepSpec::Kind::lhs;
          sw.lhs_samples = lhs_samples;
          sw.lhs_seed = seed;
        }
        return engine::sweep_points(params, sw);
      },
      py::arg("parameters"), py::arg("grid") = py::none(), py::arg("points") = py::none(),
      py::arg("lhs_samples") = 0, py::arg("seed") = 1);

  m.def(
      "_optimise",
      [](const PyShip& s, const std::vector<engine::StudyParameter>& params, const std::string& objective,
         const std::string& parameter, bool subject_to_passes, int max_evaluations, double x_tolerance_m,
         const std::string& keep, regulations::FloodingCache* cache, int threads, py::object progress) {
        engine::Study st;
        st.ship_path = s.get().source_path;
        st.parameters = params;
        st.keep = parse_keep(keep);
        engine::OptimiseSpec o;
        if (objective == "maximise_attained_index")
          o.objective = engine::Objective::maximise_attained_index;
        else if (objective == "minimise")
          o.objective = engine::Objective::minimise_parameter;
        else if (objective == "maximise")
          o.objective = engine::Objective::maximise_parameter;
        else
          throw InputError("objective", "unknown objective",
                           "maximise attained_index, or minimise/maximise a parameter");
        o.parameter = parameter;
        o.subject_to_passes = subject_to_passes;
        o.max_evaluations = max_evaluations;
        o.x_tolerance_m = x_tolerance_m;
        o.where = "optimise";
        st.optimise = o;
        regulations::IndexOptions io = index_options(threads);
        ProgressBridge bridge(std::move(progress));
        return run_interruptible(bridge, [&](ProgressCallback cb) {
          io.progress = std::move(cb);
          engine::CarvingCache carvings;
          const engine::OptimiseResult r = engine::optimise_study(s.get(), st, cache, io, {}, &carvings);
          return std::make_tuple(r.found, r.message, r.algorithm, r.best, r.history);
        });
      },
      py::arg("ship"), py::arg("parameters"), py::arg("objective"), py::arg("parameter") = "",
      py::arg("subject_to_passes") = false, py::arg("max_evaluations") = 60, py::arg("x_tolerance_m") = 1e-3,
      py::arg("keep") = "fraction", py::arg("cache") = nullptr, py::arg("threads") = 0,
      py::arg("progress") = py::none());

  m.def(
      "_load_study",
      [](const std::string& path, const PyShip& s) {
        const engine::Study st = io::read_study(path, s.get(), s.get().source_path);
        py::dict d;
        d["parameters"] = st.parameters;
        d["keep"] = st.keep == engine::KeepTanks::fraction ? "fraction" : "volume";
        d["points"] = st.sweep ? py::cast(engine::sweep_points(st.parameters, *st.sweep)) : py::none();
        if (st.optimise) {
          py::dict o;
          const auto& op = *st.optimise;
          o["objective"] = op.objective == engine::Objective::maximise_attained_index
                               ? "maximise_attained_index"
                           : op.objective == engine::Objective::minimise_parameter ? "minimise"
                                                                                   : "maximise";
          o["parameter"] = op.parameter;
          o["subject_to_passes"] = op.subject_to_passes;
          o["max_evaluations"] = op.max_evaluations;
          o["x_tolerance_m"] = op.x_tolerance_m;
          d["optimise"] = o;
        } else {
          d["optimise"] = py::none();
        }
        return d;
      },
      py::arg("path"), py::arg("ship"));
}

}  // namespace floodline::python
