// The floodline Python module (floodline._core; python/floodline/__init__.py is the public face): hulls,
// ships, hydrostatics, equilibrium, GZ and KN, damage, the index, the GM table and the IS Code criteria.
// Everything is the C++ library's own functions over the façade header: no numbers are computed here.
#include <pybind11/eigen.h>

#include <cmath>
#include <limits>

#include "common.hpp"

namespace floodline::python {

py::object to_python(const Json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

std::vector<double> doubles(const py::handle& values, const char* what) {
  py::array a;
  try {
    a = py::array::ensure(values);
  } catch (...) {
  }
  if (!a || !(a.dtype().kind() == 'f' || a.dtype().kind() == 'i' || a.dtype().kind() == 'u'))
    throw py::value_error(std::string(what) + ": expected numbers (a float or an array of floats)");
  if (a.ndim() > 1)
    throw py::value_error(std::string(what) + ": expected a number or a 1-D array, got " +
                          std::to_string(a.ndim()) + " dimensions");
  const auto f = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const double* p = f.data();
  std::vector<double> out(p, p + f.size());
  for (double v : out)
    if (!std::isfinite(v)) throw py::value_error(std::string(what) + ": values must be finite");
  return out;
}

ProgressBridge::ProgressBridge(py::object callable) : callable_(std::move(callable)) {}

ProgressCallback ProgressBridge::callback() {
  return [this](const Progress& p) {
    // parallel_for calls this one call at a time: `last_` needs no lock.
    const auto now = std::chrono::steady_clock::now();
    const bool end = p.total > 0 && p.done == p.total;
    if (!end && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (error_ || interrupted_) throw Cancelled();
    if (PyErr_CheckSignals() != 0) {  // on the main thread: Ctrl-C (KeyboardInterrupt) pending
      error_.emplace();               // takes the pending error
      throw Cancelled();
    }
    if (callable_ && !callable_.is_none()) {
      try {
        callable_(std::string(p.task), p.done, p.total);
      } catch (py::error_already_set& e) {
        error_.emplace(std::move(e));
        throw Cancelled();
      }
    }
  };
}

void ProgressBridge::raise_if_cancelled() {
  if (error_) {
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const engine::LoadCase& loadcase_of(const PyShip& s, const std::string& name) {
  return s.get().loadcase(name);
}

const compartments::DamageCase* damage_of(const PyShip& s, const std::optional<std::string>& name) {
  return name ? &s.get().damage_case(*name) : nullptr;
}

PyShip loaded(engine::Ship ship, const std::string& path) {
  auto sp = std::make_shared<const engine::Ship>(std::move(ship));
  return {sp, sp, path};
}

// A hull from numpy arrays: vertices (n, 3) float, faces (m, 3) integer indices.
PyHull hull_from_mesh(const py::handle& vertices, const py::handle& faces, std::optional<double> lpp_m,
                      std::optional<double> breadth_m) {
  const auto v = py::array::ensure(vertices);
  const auto f = py::array::ensure(faces);
  if (!v || v.ndim() != 2 || v.shape(1) != 3 || v.dtype().kind() != 'f')
    throw py::value_error("vertices: expected a float array of shape (n, 3) (x, y, z in m)");
  if (!f || f.ndim() != 2 || f.shape(1) != 3 || !(f.dtype().kind() == 'i' || f.dtype().kind() == 'u'))
    throw py::value_error("faces: expected an integer array of shape (m, 3) (vertex indices of triangles)");
  const auto vv = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  const auto ff = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(f);
  hull::TriangleMesh mesh;
  const auto nv = static_cast<std::size_t>(vv.shape(0));
  mesh.vertices.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) mesh.vertices.emplace_back(vv.at(i, 0), vv.at(i, 1), vv.at(i, 2));
  for (py::ssize_t i = 0; i < ff.shape(0); ++i) {
    std::array<std::int32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const std::int64_t idx = ff.at(i, k);
      if (idx < 0 || static_cast<std::size_t>(idx) >= nv)
        throw py::value_error("faces: index " + std::to_string(idx) + " in face " + std::to_string(i) +
                              " is outside 0.." + std::to_string(nv - 1));
      t[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(idx);
    }
    mesh.triangles.push_back(t);
  }
  hull::HullParticulars hp = hull::particulars_from_extent(mesh);
  if (lpp_m) {
    hp.length_m = *lpp_m;
    hp.x_reference_m = 0.5 * *lpp_m;
    hp.length_is_lpp = true;
  }
  if (breadth_m) hp.breadth_m = *breadth_m;
  return {std::make_shared<const hull::Hull>(hull::make_hull(std::move(mesh), hp, "numpy mesh")), {}};
}

PyHull hull_from_offsets(const py::handle& x, const py::handle& z, const py::handle& y,
                         std::optional<double> lpp_m) {
  const auto xs = doubles(x, "x_m"), zs = doubles(z, "z_m"), ys = doubles(y, "half_breadth_m");
  if (xs.size() != zs.size() || xs.size() != ys.size())
    throw py::value_error("offsets: x_m, z_m and half_breadth_m must have the same length");
  std::vector<hull::Station> stations;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (stations.empty() || stations.back().x_m != xs[i]) stations.push_back({xs[i], {}, {}});
    stations.back().z_m.push_back(zs[i]);
    stations.back().half_breadth_m.push_back(ys[i]);
  }
  hull::TriangleMesh mesh = hull::loft_stations(stations, "offsets");
  hull::HullParticulars hp = hull::particulars_from_extent(mesh);
  if (lpp_m) {
    hp.length_m = *lpp_m;
    hp.x_reference_m = 0.5 * *lpp_m;
    hp.length_is_lpp = true;
  }
  return {std::make_shared<const hull::Hull>(hull::make_hull(std::move(mesh), hp, "offsets")), {}};
}

const hull::Hull& hull_of(const py::object& o, hull::Environment* env) {
  if (py::isinstance<PyShip>(o)) {
    const PyShip& s = o.cast<const PyShip&>();
    *env = s.get().environment;
    return s.get().hull;
  }
  const PyHull& h = o.cast<const PyHull&>();
  *env = h.environment;
  return *h.hull;
}

std::string hydrostatics_repr(const hull::Hydrostatics& h) {
  return "Hydrostatics(draft_m=" + py::repr(py::float_(h.waterplane.draft_m)).cast<std::string>() +
         ", displacement_t=" + py::repr(py::float_(h.displacement_t)).cast<std::string>() +
         ", kmt_m=" + py::repr(py::float_(h.kmt_m)).cast<std::string>() +
         ", lcb_m=" + py::repr(py::float_(h.lcb_m)).cast<std::string>() +
         ", cb=" + py::repr(py::float_(h.cb)).cast<std::string>() + ")";
}

py::dict gz_arrays(const std::vector<hull::GzPoint>& pts, double sign) {
  py::array_t<double> heel(static_cast<py::ssize_t>(pts.size())), gz(static_cast<py::ssize_t>(pts.size()));
  auto h = heel.mutable_unchecked<1>();
  auto g = gz.mutable_unchecked<1>();
  py::list status;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    h(k) = pts[i].heel_rad * kDegPerRad;
    g(k) = pts[i].status == hull::EquilibriumStatus::converged ? sign * pts[i].gz_m : kNaN;
    status.append(hull::to_string(pts[i].status));
  }
  py::dict d;
  d["heel_deg"] = heel;
  d["gz_m"] = gz;
  d["status"] = status;
  return d;
}

regulations::IndexResult run_index(const PyShip& s, std::optional<std::string> edition, int threads,
                                   py::object progress, regulations::FloodingCache* cache, bool full_curves) {
  std::optional<regulations::Edition> ed;
  if (edition) {
    if (*edition == "2009")
      ed = regulations::Edition::solas2009;
    else if (*edition == "2020")
      ed = regulations::Edition::solas2020;
    else
      throw InputError("edition", "unknown edition '" + printable_excerpt(*edition) + "'",
                       "give 2009 or 2020");
  }
  if (threads < 0 || threads > kMaxThreads)
    throw InputError("threads", "must be 0 (every core) to " + std::to_string(kMaxThreads), "");
  ProgressBridge bridge(std::move(progress));
  return run_interruptible(bridge, [&](ProgressCallback cb) {
    regulations::IndexOptions o;
    o.threads = threads;
    o.progress = std::move(cb);
    o.cache = cache;
    o.stop_gz_curves_at_targets = !full_curves;
    return engine::subdivision_index(s.get(), ed, o);
  });
}

}  // namespace

void bind_core(py::module_& m) {
  // ---- hulls ------------------------------------------------------------------------------------------
  py::class_<PyHull>(m, "Hull", "A closed hull mesh, validated; hydrostatics integrate it exactly.")
      .def_static(
          "box",
          [](double l, double b, double d) {
            return PyHull{std::make_shared<const hull::Hull>(
                              hull::make_hull(hull::make_box_mesh(l, b, d), {l, b, d, 0.5 * l, true}, "box")),
                          {}};
          },
          py::arg("length_m"), py::arg("breadth_m"), py::arg("depth_m"), "A box hull, AP at x = 0.")
      .def_static(
          "wigley",
          [](double l, double b, double t, double d, int stations, int waterlines) {
            hull::WigleyParameters w{l, b, t, d, stations, waterlines};
            return PyHull{std::make_shared<const hull::Hull>(
                              hull::make_hull(hull::make_wigley_mesh(w), {l, b, d, 0.5 * l, true}, "wigley")),
                          {}};
          },
          py::arg("length_m") = 100.0, py::arg("breadth_m") = 10.0, py::arg("draft_m") = 6.25,
          py::arg("depth_m") = 10.0, py::arg("stations") = 81, py::arg("waterlines") = 41,
          "The Wigley hull y = (B/2)(1 − (2x'/L)²)(1 − (z/T)²), meshed from stations × waterlines.")
      .def_static("from_mesh", &hull_from_mesh, py::arg("vertices"), py::arg("faces"),
                  py::arg("lpp_m") = py::none(), py::arg("breadth_m") = py::none(),
                  "A hull from arrays: vertices (n, 3) float64 in m (x forward from the AP, y to port, z up "
                  "from the keel), faces (m, 3) integer, outward. Validated (closed, oriented, no "
                  "self-intersections): floodline.InputError otherwise.")
      .def_static("from_offsets", &hull_from_offsets, py::arg("x_m"), py::arg("z_m"),
                  py::arg("half_breadth_m"), py::arg("lpp_m") = py::none(),
                  "A hull from an offsets table (one row per point: stations in increasing x, each from the "
                  "keel up), as the ship file's offsets CSV.")
      .def_property_readonly("triangles", [](const PyHull& h) { return h.hull->mesh().triangles.size(); })
      .def_property_readonly("volume_m3", [](const PyHull& h) { return h.hull->total_volume_m3(); })
      .def_property_readonly("length_m", [](const PyHull& h) { return h.hull->particulars().length_m; })
      .def_property_readonly("breadth_m", [](const PyHull& h) { return h.hull->particulars().breadth_m; })
      .def_property_readonly("depth_m", [](const PyHull& h) { return h.hull->particulars().depth_m; })
      .def_property_readonly("vertices",
                             [](const PyHull& h) {
                               const auto& v = h.hull->mesh().vertices;
                               py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
                               auto r = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < v.size(); ++i)
                                 for (int k = 0; k < 3; ++k) r(static_cast<py::ssize_t>(i), k) = v[i][k];
                               return a;
                             })
      .def_property_readonly(
          "faces",
          [](const PyHull& h) {
            const auto& t = h.hull->mesh().triangles;
            py::array_t<std::int32_t> a({static_cast<py::ssize_t>(t.size()), py::ssize_t{3}});
            auto r = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < t.size(); ++i)
              for (std::size_t k = 0; k < 3; ++k)
                r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = t[i][k];
            return a;
          })
      .def("__repr__", [](const PyHull& h) {
        const auto& p = h.hull->particulars();
        return "Hull(length_m=" + std::to_string(p.length_m) + ", breadth_m=" + std::to_string(p.breadth_m) +
               ", depth_m=" + std::to_string(p.depth_m) +
               ", triangles=" + std::to_string(h.hull->mesh().triangles.size()) + ")";
      });

  // ---- hydrostatics -----------------------------------------------------------------------------------
  py::class_<hull::Hydrostatics>(m, "Hydrostatics", "Hydrostatics at one waterplane (m, t, m², m⁴).")
      .def_property_readonly("draft_m", [](const hull::Hydrostatics& h) { return h.waterplane.draft_m; })
      .def_property_readonly("heel_deg",
                             [](const hull::Hydrostatics& h) { return h.waterplane.heel_rad * kDegPerRad; })
      .def_property_readonly("trim_m", [](const hull::Hydrostatics& h) { return h.waterplane.trim_m; })
      .def_property_readonly("status", [](const hull::Hydrostatics& h) { return hull::to_string(h.status); })
      .def_readonly("volume_m3", &hull::Hydrostatics::volume_m3)
      .def_readonly("displacement_t", &hull::Hydrostatics::displacement_t)
      .def_readonly("lcb_m", &hull::Hydrostatics::lcb_m)
      .def_readonly("tcb_m", &hull::Hydrostatics::tcb_m)
      .def_readonly("kb_m", &hull::Hydrostatics::kb_m)
      .def_readonly("waterplane_area_m2", &hull::Hydrostatics::waterplane_area_m2)
      .def_readonly("lcf_m", &hull::Hydrostatics::lcf_m)
      .def_readonly("tcf_m", &hull::Hydrostatics::tcf_m)
      .def_readonly("it_m4", &hull::Hydrostatics::it_m4)
      .def_readonly("il_m4", &hull::Hydrostatics::il_m4)
      .def_readonly("bmt_m", &hull::Hydrostatics::bmt_m)
      .def_readonly("bml_m", &hull::Hydrostatics::bml_m)
      .def_readonly("kmt_m", &hull::Hydrostatics::kmt_m)
      .def_readonly("kml_m", &hull::Hydrostatics::kml_m)
      .def_readonly("tpc_t_per_cm", &hull::Hydrostatics::tpc_t_per_cm)
      .def_readonly("mct_tm_per_cm", &hull::Hydrostatics::mct_tm_per_cm)
      .def_readonly("lwl_m", &hull::Hydrostatics::lwl_m)
      .def_readonly("bwl_m", &hull::Hydrostatics::bwl_m)
      .def_readonly("cb", &hull::Hydrostatics::cb)
      .def_readonly("cp", &hull::Hydrostatics::cp)
      .def_readonly("cm", &hull::Hydrostatics::cm)
      .def_readonly("cwp", &hull::Hydrostatics::cwp)
      .def_readonly("wetted_area_m2", &hull::Hydrostatics::wetted_area_m2)
      .def_readonly("midship_area_m2", &hull::Hydrostatics::midship_area_m2)
      .def(
          "to_dict", [](const hull::Hydrostatics& h) { return to_python(io::to_json(h)); },
          "The record of `floodline hydrostatics --json`, same keys and numbers.")
      .def("__repr__", &hydrostatics_repr);

  m.def(
      "hydrostatics",
      [](const py::object& hull_or_ship, double draft_m, double heel_deg, double trim_m) {
        hull::Environment env;
        const hull::Hull& h = hull_of(hull_or_ship, &env);
        py::gil_scoped_release release;
        return hull::hydrostatics(h, {draft_m, heel_deg * kRadPerDeg, trim_m}, env);
      },
      py::arg("hull_or_ship"), py::arg("draft_m"), py::arg("heel_deg") = 0.0, py::arg("trim_m") = 0.0,
      "Exact hydrostatics of the hull under the plane at draft (m, amidships), heel (deg, + starboard down) "
      "and trim (m, + by the stern). O(triangles near the waterline); the mesh is not copied.");
  m.def(
      "_hydrostatic_table",
      [](const py::object& hull_or_ship, const py::handle& drafts, double heel_deg, double trim_m) {
        hull::Environment env;
        const hull::Hull& h = hull_of(hull_or_ship, &env);
        const auto ds = doubles(drafts, "drafts_m");
        std::vector<hull::Hydrostatics> out;
        {
          py::gil_scoped_release release;
          out.reserve(ds.size());
          for (double d : ds) out.push_back(hull::hydrostatics(h, {d, heel_deg * kRadPerDeg, trim_m}, env));
        }
        return out;
      },
      py::arg("hull_or_ship"), py::arg("drafts_m"), py::arg("heel_deg") = 0.0, py::arg("trim_m") = 0.0);

  // ---- ships --------------------------------------------------------------------------------------------
  py::class_<PyShip>(m, "Ship",
                     "A ship read from its YAML file (docs/ship-file.md), immutable; variants are new Ships.")
      .def_property_readonly("name", [](const PyShip& s) { return s.get().info.name; })
      .def_property_readonly("source_path", [](const PyShip& s) { return s.get().source_path; })
      .def_property_readonly(
          "hull",
          [](const PyShip& s) {
            // The ship's own hull, shared (aliasing shared_ptr: kept alive by the ship).
            return PyHull{std::shared_ptr<const hull::Hull>(s.ship, &s.ship->hull), s.get().environment};
          })
      .def_property_readonly("loadcases",
                             [](const PyShip& s) {
                               std::vector<std::string> n;
                               for (const auto& l : s.get().loadcases) n.push_back(l.name);
                               return n;
                             })
      .def_property_readonly("damage_cases",
                             [](const PyShip& s) {
                               py::dict d;
                               for (const auto& c : s.get().damage_cases) {
                                 py::list names;
                                 for (auto i : c.compartments) names.append(s.get().compartments[i].name);
                                 d[py::str(c.name)] = names;
                               }
                               return d;
                             })
      .def_property_readonly("compartments",
                             [](const PyShip& s) {
                               py::list out;
                               for (const auto& c : s.get().compartments) {
                                 py::dict d;
                                 d["name"] = c.name;
                                 d["type"] = compartments::to_string(c.type);
                                 d["volume_m3"] = c.volume_m3;
                                 d["x_m"] = py::make_tuple(c.region.x_m[0], c.region.x_m[1]);
                                 d["y_m"] = py::make_tuple(c.region.y_m[0], c.region.y_m[1]);
                                 d["z_m"] = py::make_tuple(c.region.z_m[0], c.region.z_m[1]);
                                 d["from_mesh"] = c.from_mesh();
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly("openings",
                             [](const PyShip& s) {
                               py::list out;
                               for (const auto& o : s.get().openings) {
                                 py::dict d;
                                 d["name"] = o.name;
                                 d["position_m"] =
                                     py::make_tuple(o.position_m.x(), o.position_m.y(), o.position_m.z());
                                 d["kind"] = compartments::to_string(o.kind);
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly(
          "immersion_limits",
          [](const PyShip& s) {
            py::list out;
            if (!s.get().subdivision) return out;
            for (const auto& l : s.get().subdivision->data.immersion_limits) {
              py::dict d;
              d["name"] = l.name;
              d["stages"] = l.stages == regulations::ImmersionStages::final_stage ? "final" : "every";
              py::list points;
              for (const auto& p : l.points_m) points.append(py::make_tuple(p.x(), p.y(), p.z()));
              d["points_m"] = points;
              out.append(d);
            }
            return out;
          })
      .def_property_readonly("warnings", [](const PyShip& s) { return s.get().warnings; })
      .def(
          "write",
          [](const PyShip& s, const std::string& path) {
            io::write_ship_variant(s.base_path, *s.base, s.get(), path);
          },
          py::arg("path"),
          "Writes the ship as a ship file: the file it was read from with what changed (compartment boxes, "
          "zone limits, tank contents) replaced to 17 digits, paths re-based. `floodline index` of the file "
          "reproduces this ship's index bit for bit.")
      .def(
          "with_tank_fill",
          [](const PyShip& s, const std::string& loadcase, const std::string& tank,
             std::optional<double> fraction, std::optional<double> volume_m3) {
            if (fraction.has_value() == volume_m3.has_value())
              throw py::value_error("with_tank_fill: give fraction or volume_m3 (one of them)");
            engine::Ship v = s.get();
            v.loadcase(loadcase);  // InputError listing the names when there is none
            engine::LoadCase* lcp = nullptr;
            for (auto& l : v.loadcases)
              if (l.name == loadcase) lcp = &l;
            engine::LoadCase& lc = *lcp;
            std::size_t idx = v.compartments.size();
            for (std::size_t i = 0; i < v.compartments.size(); ++i)
              if (v.compartments[i].name == tank) idx = i;
            if (idx == v.compartments.size())
              throw InputError("tank '" + printable_excerpt(tank) + "'", "no such compartment",
                               "name a tank");
            const compartments::FillKind kind =
                fraction ? compartments::FillKind::fraction : compartments::FillKind::volume_m3;
            const double value = fraction ? *fraction : *volume_m3;
            const double vol = compartments::tank_fill_volume_m3(v.compartments[idx], kind, value,
                                                                 "load case " + loadcase + ", tank " + tank);
            bool found = false;
            for (std::size_t k = 0; k < lc.condition.tanks.size(); ++k)
              if (lc.condition.tanks[k].tank == idx) {
                lc.condition.tanks[k].volume_m3 = vol;
                if (k < lc.fills.size()) lc.fills[k] = {kind, value};
                found = true;
              }
            if (!found) {
              lc.condition.tanks.push_back({idx, vol, 1.025});
              if (!lc.fills.empty() || lc.condition.tanks.size() == 1) lc.fills.push_back({kind, value});
            }
            if (lc.totals) engine::resolve_totals(v, lc);
            return PyShip{std::make_shared<const engine::Ship>(std::move(v)), s.base, s.base_path};
          },
          py::arg("loadcase"), py::arg("tank"), py::kw_only(), py::arg("fraction") = py::none(),
          py::arg("volume_m3") = py::none(),
          "A copy of the ship with a tank of a load case filled to a fraction of its capacity or a volume "
          "(sea water 1.025 t/m³ for a tank the load case did not list); a simple-form load case keeps its "
          "totals (the fixed item is derived again).")
      .def("__repr__", [](const PyShip& s) {
        return "Ship(name=" + py::repr(py::str(s.get().info.name)).cast<std::string>() +
               ", loadcases=" + std::to_string(s.get().loadcases.size()) +
               ", compartments=" + std::to_string(s.get().compartments.size()) +
               ", damage_cases=" + std::to_string(s.get().damage_cases.size()) + ")";
      });

  m.def(
      "load_ship",
      [](const std::string& path) {
        std::optional<engine::Ship> s;
        {
          py::gil_scoped_release release;
          s.emplace(io::load_ship(path));
        }
        return loaded(std::move(*s), path);
      },
      py::arg("path"),
      "Reads a ship file (YAML). Bad input raises floodline.InputError (a ValueError) with the same "
      "file:line (key …) message as the command line.");

  // ---- equilibrium, GZ, KN -------------------------------------------------------------------------------
  // On its side or on end a waterplane has no draft or trim: None there, as in to_dict().
  auto plane = [](double (*figure)(const hull::Equilibrium&)) {
    return [figure](const hull::Equilibrium& e) -> py::object {
      return e.waterplane_defined ? py::object(py::float_(figure(e))) : py::object(py::none());
    };
  };
  auto draft = plane([](const hull::Equilibrium& e) { return e.waterplane.draft_m; });
  auto trim = plane([](const hull::Equilibrium& e) { return e.waterplane.trim_m; });
  py::class_<hull::Equilibrium>(
      m, "Equilibrium",
      "A floating position: drafts (m), heel (deg), trim (m), GM (m). Drafts and trim "
      "are None on its side or on end.")
      .def_property_readonly("status", [](const hull::Equilibrium& e) { return hull::to_string(e.status); })
      .def_property_readonly("draft_m", draft)
      .def_property_readonly("draft_aft_m", plane([](const hull::Equilibrium& e) { return e.draft_aft_m; }))
      .def_property_readonly("draft_fwd_m", plane([](const hull::Equilibrium& e) { return e.draft_fwd_m; }))
      .def_property_readonly("heel_deg",
                             [](const hull::Equilibrium& e) { return e.attitude.heel_rad * kDegPerRad; })
      .def_property_readonly("trim_m", trim)
      .def_readonly("gm_m", &hull::Equilibrium::gm_m)
      .def_readonly("gm_solid_m", &hull::Equilibrium::gm_solid_m)
      .def_readonly("gml_m", &hull::Equilibrium::gml_m)
      .def_readonly("displacement_t", &hull::Equilibrium::displacement_t)
      .def_readonly("free_surface_moment_tm", &hull::Equilibrium::free_surface_moment_tm)
      .def_property_readonly("kg_m", [](const hull::Equilibrium& e) { return e.centre_of_gravity_m.z(); })
      .def_property_readonly("centre_of_gravity_m",
                             [](const hull::Equilibrium& e) {
                               return py::make_tuple(e.centre_of_gravity_m.x(), e.centre_of_gravity_m.y(),
                                                     e.centre_of_gravity_m.z());
                             })
      .def("to_dict", [](const hull::Equilibrium& e) { return to_python(io::to_json(e)); })
      .def("__repr__", [draft, trim](const hull::Equilibrium& e) {
        return "Equilibrium(status='" + std::string(hull::to_string(e.status)) +
               "', draft_m=" + py::repr(draft(e)).cast<std::string>() +
               ", heel_deg=" + py::repr(py::float_(e.attitude.heel_rad * kDegPerRad)).cast<std::string>() +
               ", trim_m=" + py::repr(trim(e)).cast<std::string>() +
               ", gm_m=" + py::repr(py::float_(e.gm_m)).cast<std::string>() + ")";
      });

  m.def(
      "equilibrium",
      [](const PyShip& s, const std::string& loadcase) {
        const auto& lc = loadcase_of(s, loadcase);
        py::gil_scoped_release release;
        return engine::loading_summary(s.get(), lc).equilibrium;
      },
      py::arg("ship"), py::arg("loadcase"), "The intact free-floating equilibrium of a load case.");

  m.def(
      "_loadcase",
      [](const PyShip& s, const std::string& loadcase) {
        const auto& lc = loadcase_of(s, loadcase);
        std::optional<compartments::LoadingSummary> sum;
        {
          py::gil_scoped_release release;
          sum.emplace(engine::loading_summary(s.get(), lc));
        }
        return to_python(io::loadcase_json(s.get(), lc, *sum));
      },
      py::arg("ship"), py::arg("loadcase"));

  m.def(
      "_gz_curve",
      [](const PyShip& s, const std::string& loadcase, const py::handle& heels,
         std::optional<std::string> damage) {
        const auto hs = doubles(heels, "heels_deg");
        const auto& lc = loadcase_of(s, loadcase);
        const auto* dc = damage_of(s, damage);
        py::dict d;
        if (!dc) {
          engine::IntactStability st;
          {
            py::gil_scoped_release release;
            st = engine::intact_stability(s.get(), lc, hs);
          }
          d = gz_arrays(st.gz.points, 1.0);
          d["equilibrium"] = st.equilibrium;
          d["gz_max_m"] = st.gz.gz_max_m;
          d["heel_at_gz_max_deg"] = st.gz.heel_at_gz_max_rad * kDegPerRad;
          d["range_deg"] = st.gz.range_rad * kDegPerRad;
          d["vanishing_angle_deg"] = st.gz.vanishing_found ? st.gz.vanishing_angle_rad * kDegPerRad : kNaN;
          d["status"] = std::string(hull::to_string(st.gz.status));
          d["points_status"] = gz_arrays(st.gz.points, 1.0)["status"];
          return d;
        }
        // After damage: heels measured from the damaged equilibrium in the direction of the heel (as `gz`).
        compartments::DamageResult r;
        {
          py::gil_scoped_release release;
          compartments::FloodingOptions o;
          double step = hs.size() > 1 ? hs[1] - hs[0] : 1.0;
          o.gz_step_deg = step > 0 ? step : 1.0;
          o.gz_extent_deg = hs.empty() ? 60.0 : hs.back();
          r = engine::damage_stability(s.get(), lc, *dc, o);
        }
        d = gz_arrays(r.gz, 1.0);
        d["equilibrium"] = r.equilibrium;
        d["gz_max_m"] = r.gz_max_m;
        d["heel_at_gz_max_deg"] = r.heel_at_gz_max_rad * kDegPerRad;
        d["range_deg"] = r.range_rad * kDegPerRad;
        d["vanishing_angle_deg"] = r.vanishing_found ? r.theta_v_rad * kDegPerRad : kNaN;
        d["status"] = std::string(compartments::to_string(r.status));
        d["points_status"] = gz_arrays(r.gz, 1.0)["status"];
        return d;
      },
      py::arg("ship"), py::arg("loadcase"), py::arg("heels_deg"), py::arg("damage") = py::none());

  m.def(
      "_gz_hull",
      [](const PyHull& h, double displacement_t, std::array<double, 3> g, const py::handle& heels) {
        const auto hs = doubles(heels, "heels_deg");
        std::vector<double> rad;
        for (double v : hs) rad.push_back(v * kRadPerDeg);
        if (!(displacement_t > 0)) throw InputError("displacement_t", "must be positive", "give tonnes > 0");
        hull::GzCurve c;
        {
          py::gil_scoped_release release;
          c = hull::gz_curve(*h.hull, {displacement_t, {g[0], g[1], g[2]}}, rad, h.environment);
        }
        py::dict d = gz_arrays(c.points, 1.0);
        d["points_status"] = d["status"];
        d["equilibrium"] = py::none();
        d["gz_max_m"] = c.gz_max_m;
        d["heel_at_gz_max_deg"] = c.heel_at_gz_max_rad * kDegPerRad;
        d["range_deg"] = c.range_rad * kDegPerRad;
        d["vanishing_angle_deg"] = c.vanishing_found ? c.vanishing_angle_rad * kDegPerRad : kNaN;
        d["status"] = std::string(hull::to_string(c.status));
        return d;
      },
      py::arg("hull"), py::arg("displacement_t"), py::arg("centre_of_gravity_m"), py::arg("heels_deg"));

  m.def(
      "kn",
      [](const py::object& hull_or_ship, const py::handle& displacements, const py::handle& heels,
         std::optional<double> lcg_m) {
        hull::Environment env;
        const hull::Hull& h = hull_of(hull_or_ship, &env);
        const auto ds = doubles(displacements, "displacements_t");
        const auto hs = doubles(heels, "heels_deg");
        std::vector<double> heels_rad;
        for (double v : hs) heels_rad.push_back(v * kRadPerDeg);
        py::array_t<double> out({static_cast<py::ssize_t>(ds.size()), static_cast<py::ssize_t>(hs.size())});
        auto r = out.mutable_unchecked<2>();
        std::vector<std::vector<hull::GzPoint>> rows(ds.size());
        {
          py::gil_scoped_release release;
          for (std::size_t i = 0; i < ds.size(); ++i) {
            if (!(ds[i] > 0)) throw InputError("displacements_t", "must be positive", "give tonnes > 0");
            const double x = lcg_m ? *lcg_m : hull::level_hydrostatics(h, ds[i], env).lcb_m;
            rows[i] = hull::kn_curve(h, ds[i], x, heels_rad, env);
          }
        }
        for (std::size_t i = 0; i < ds.size(); ++i)
          for (std::size_t j = 0; j < hs.size(); ++j)
            r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) =
                rows[i][j].status == hull::EquilibriumStatus::converged ? rows[i][j].gz_m : kNaN;
        return out;
      },
      py::arg("hull_or_ship"), py::arg("displacements_t"), py::arg("heels_deg"),
      py::arg("lcg_m") = py::none(),
      "KN cross curves (m): an array [displacement, heel], G on the baseline above the level LCB (or at "
      "lcg_m), free trim; NaN where the hull has no floating position.");

  // ---- damage, cases, index, GM table, intact criteria
  // -----------------------------------------------------
  m.def(
      "_damage",
      [](const PyShip& s, const std::string& loadcase, const std::string& damage, const std::string& method,
         bool tanks_keep_liquid) {
        const auto& lc = loadcase_of(s, loadcase);
        const auto& dc = s.get().damage_case(damage);
        compartments::FloodingOptions o;
        if (method == "lost_buoyancy")
          o.method = compartments::FloodingMethod::lost_buoyancy;
        else if (method == "added_weight")
          o.method = compartments::FloodingMethod::added_weight;
        else
          throw InputError("method", "unknown method '" + printable_excerpt(method) + "'",
                           "give lost_buoyancy or added_weight");
        o.breached_tanks_keep_liquid = tanks_keep_liquid;
        compartments::DamageResult r;
        {
          py::gil_scoped_release release;
          r = engine::damage_stability(s.get(), lc, dc, o);
        }
        return to_python(io::to_json(r));
      },
      py::arg("ship"), py::arg("loadcase"), py::arg("damage"), py::arg("method") = "lost_buoyancy",
      py::arg("tanks_keep_liquid") = false);

  m.def(
      "_cases",
      [](const PyShip& s) {
        const auto cases = engine::generated_cases(s.get());
        Json arr = Json::array();
        for (const auto& g : cases) arr.push_back(io::case_json(s.get(), g));
        return to_python(arr);
      },
      py::arg("ship"));

  py::class_<regulations::FloodingCache>(
      m, "FloodingCache", "Flooding calculations kept between indices of variants (bit-identical).")
      .def(py::init<>());

  m.def(
      "_index",
      [](const PyShip& s, std::optional<std::string> edition, int threads, py::object progress,
         regulations::FloodingCache* cache, bool full_curves) {
        const auto r = run_index(s, edition, threads, std::move(progress), cache, full_curves);
        Json doc = io::index_json(s.get(), r, edition.value_or("2009"));
        io::add_ship_notes(doc, s.get(), r.warnings);  // as `floodline index --json`
        return to_python(doc);
      },
      py::arg("ship"), py::arg("edition") = py::none(), py::arg("threads") = 0,
      py::arg("progress") = py::none(), py::arg("cache") = nullptr, py::arg("full_curves") = false);

  m.def(
      "_gm_table",
      [](const PyShip& s, const std::string& which) {
        const auto w = engine::parse_damaged_gm(which, "which " + which);
        dynamics::GmTable t;
        {
          py::gil_scoped_release release;
          t = engine::damage_gm_table(s.get(), w);
        }
        py::array_t<double> gm(
            {static_cast<py::ssize_t>(t.rows.size()), static_cast<py::ssize_t>(t.loadcases.size())});
        auto r = gm.mutable_unchecked<2>();
        py::list cases, comps;
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
          cases.append(t.rows[i].damage_case);
          comps.append(t.rows[i].compartment);
          for (std::size_t j = 0; j < t.loadcases.size(); ++j)
            r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = t.rows[i].gm_m[j];
        }
        py::dict d;
        d["loadcases"] = t.loadcases;
        d["intact_gm_m"] =
            py::array_t<double>(static_cast<py::ssize_t>(t.intact_gm_m.size()), t.intact_gm_m.data());
        d["damage_cases"] = cases;
        d["compartments"] = comps;
        d["gm_m"] = gm;
        return d;
      },
      py::arg("ship"), py::arg("which") = "lost_buoyancy");

  m.def(
      "_intact",
      [](const PyShip& s, const std::string& loadcase) {
        const auto& lc = loadcase_of(s, loadcase);
        engine::IntactCriteria c;
        {
          py::gil_scoped_release release;
          c = engine::intact_criteria(s.get(), lc);
        }
        Json doc = io::to_json(c);
        io::add_ship_notes(doc, s.get());  // as `floodline intact --json`
        return to_python(doc);
      },
      py::arg("ship"), py::arg("loadcase"));
}

}  // namespace floodline::python

PYBIND11_MODULE(_core, m) {
  namespace fp = floodline::python;
  namespace py = pybind11;
  m.doc() = "floodline's C++ library (the public module is `floodline`)";
  // Input errors: one Python type, a ValueError, with the command line's message (file:line (key …): what.
  // Fix: how). MeshError is an InputError and arrives as one.
  py::register_exception<floodline::InputError>(m, "InputError", PyExc_ValueError);
  fp::bind_core(m);
  fp::bind_study(m);
  fp::bind_roll(m);
}
