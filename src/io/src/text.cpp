#include "floodline/io/text.hpp"

#include <cmath>
#include <sstream>

#include "floodline/base/error.hpp"
#include "text_detail.hpp"

namespace floodline::io {

namespace {
double parse_number(const std::string& s, const std::string& option, const std::string& text) {
  double v = 0;
  if (!io::parse_finite(s, &v) || std::abs(v) > 1e12)
    throw InputError(option + " " + text,
                     "'" + printable_excerpt(s) + "' is not a finite number of magnitude at most 1e12",
                     "write A:STEP:B or a single number");
  return v;
}
}  // namespace

std::vector<double> parse_range(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  if (parts.size() == 1) return {parse_number(parts[0], option, text)};
  if (parts.size() != 3) throw InputError(option + " " + text, "expected A:STEP:B", "for example 0:5:60");
  const double a = parse_number(parts[0], option, text), step = parse_number(parts[1], option, text),
               b = parse_number(parts[2], option, text);
  if (step == 0.0) throw InputError(option + " " + text, "the step is zero", "give a non-zero step");
  if ((b - a) * step < 0.0)
    throw InputError(option + " " + text, "the step goes away from the end value",
                     "flip the sign of the step");
  const double count = std::floor((b - a) / step + 1e-9) + 1.0;
  if (count > 100000) throw InputError(option + " " + text, "more than 100 000 values", "use a larger step");
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(a + i * step);
  return out;
}

}  // namespace floodline::io
