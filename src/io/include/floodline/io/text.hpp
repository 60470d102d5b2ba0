#pragma once
// Text that users type: ranges of values ("A:STEP:B").
#include <string>
#include <vector>

namespace floodline::io {

// "A:STEP:B" -> A, A+STEP, ..., up to B (inclusive within 1e-9 of a step); a single number -> one value.
// Throws InputError naming `where` (the key or option the text came from) on malformed text, a zero step,
// a step of the wrong sign or more than 100 000 values.
std::vector<double> parse_range(const std::string& text, const std::string& where);

}  // namespace floodline::io
