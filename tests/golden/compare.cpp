// golden_compare: runs a floodline command and compares its stdout and exit status with a committed
// baseline (tests/golden/out/NAME.out and NAME.rc), number by number.
//
//   golden_compare BASELINE_PREFIX -- EXE ARGS...
//
// The text between numbers must match exactly. A number matches when
//   |got − expected| ≤ max(1e-9, 1e-7·|expected|, half a unit of the last printed digit + 1e-12)
// The 1e-9 is the tolerance of the equilibrium and GZ solvers (to 1e-9 m), 1e-7 relative covers the
// last digits of a 17-digit JSON double after a different but equally valid summation order, and half a
// unit of the printed digit lets a rounded table value flip at a .5 boundary. Anything beyond is a change in
// a result: the test fails and prints the first differences.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Token {
  bool number = false;
  std::string text;
  double value = 0.0;
  double printed_unit = 0.0;  // 10^-(decimals printed), 0 for an exponent form
};

bool starts_number(const std::string& s, std::size_t i) {
  if (std::isdigit(static_cast<unsigned char>(s[i]))) return true;
  if ((s[i] == '-' || s[i] == '+' || s[i] == '.') && i + 1 < s.size()) {
    const char n = s[i + 1];
    if (std::isdigit(static_cast<unsigned char>(n)))
      return i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]));
    if (s[i] != '.' && n == '.' && i + 2 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 2])))
      return true;
  }
  return false;
}

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::string text;
  std::size_t i = 0;
  auto flush = [&] {
    if (!text.empty()) out.push_back({false, text, 0.0, 0.0});
    text.clear();
  };
  while (i < s.size()) {
    // A number is not split from letters before it ("LC1" stays text, "D5" too): identifiers are text.
    const bool after_word = i > 0 && (std::isalpha(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
    if (!after_word && starts_number(s, i)) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str() + i, &end);
      const std::size_t n = static_cast<std::size_t>(end - (s.c_str() + i));
      if (n > 0) {
        flush();
        const std::string lit = s.substr(i, n);
        double unit = 0.0;
        const auto e = lit.find_first_of("eE");
        const auto dot = lit.find('.');
        if (e == std::string::npos) {
          const std::size_t decimals = dot == std::string::npos ? 0 : lit.size() - dot - 1;
          unit = std::pow(10.0, -static_cast<double>(decimals));
        }
        out.push_back({true, lit, v, unit});
        i += n;
        continue;
      }
    }
    text += s[i++];
  }
  flush();
  return out;
}

bool close(const Token& got, const Token& want) {
  if (!std::isfinite(want.value) || !std::isfinite(got.value)) return got.text == want.text;
  const double d = std::abs(got.value - want.value);
  const double tol = std::max({1e-9, 1e-7 * std::abs(want.value), 0.5 * want.printed_unit + 1e-12});
  return d <= tol;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int line_of(const std::vector<Token>& toks, std::size_t k) {
  int line = 1;
  for (std::size_t i = 0; i < k && i < toks.size(); ++i)
    for (char c : toks[i].text) line += c == '\n';
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || std::string(argv[2]) != "--") {
    std::cerr << "usage: golden_compare BASELINE_PREFIX -- EXE ARGS...\n";
    return 2;
  }
  const std::string prefix = argv[1];
  int pipefd[2];
  if (pipe(pipefd) != 0) return 2;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipefd[1], STDOUT_FILENO);
    close(pipefd[0]);
    close(pipefd[1]);
    execv(argv[3], argv + 3);
    std::perror("execv");
    _exit(127);
  }
  close(pipefd[1]);
  std::string got;
  char buf[65536];
  for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);

  const std::string want = read_file(prefix + ".out");
  const int want_rc = std::atoi(read_file(prefix + ".rc").c_str());
  int failures = 0;
  if (rc != want_rc) {
    std::cout << "exit status " << rc << ", baseline " << want_rc << "\n";
    ++failures;
  }
  const auto a = tokenize(got), b = tokenize(want);
  if (a.size() != b.size()) {
    std::cout << "output has " << a.size() << " tokens, baseline " << b.size() << "\n";
    ++failures;
  }
  for (std::size_t k = 0; k < std::min(a.size(), b.size()) && failures < 20; ++k) {
    const bool same = a[k].number && b[k].number ? close(a[k], b[k]) : a[k].text == b[k].text;
    if (!same) {
      std::cout << "line " << line_of(b, k) << ": got '" << a[k].text << "', baseline '" << b[k].text
                << "'\n";
      ++failures;
    }
  }
  if (failures) {
    std::cout << prefix
              << ": differs from the baseline (re-record with tests/golden/record.sh only for a "
                 "change you can explain)\n";
    return 1;
  }
  return 0;
}
