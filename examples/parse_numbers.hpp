// Number parsing for the example tools, free of Eigen so that its unit test (and a fuzzer)
// compiles in a moment.
#pragma once

#include <cmath>
#include <cstdlib>
#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rigid_convert {

/// A user error (bad count, bad number, not a rotation, ...): reported with exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Splits a line at spaces, tabs and commas (empty fields between commas are dropped).
inline void split_fields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !sep(line[i])) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
}

/// Calls record(fields) for each line of `in` that has fields after its `#` comment is cut
/// (split as split_fields). An InputError thrown by record is rethrown prefixed with
/// "<name>: line <n>: ", so every tool that reads a file names the bad line the same way.
template <class Record>
void for_each_record(std::istream& in, const std::string& name, Record&& record) {
  std::vector<std::string_view> f;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    line = line.substr(0, line.find('#'));
    split_fields(line, f);
    if (f.empty()) continue;
    try {
      record(f);
    } catch (const InputError& e) {
      throw InputError(name + ": line " + std::to_string(line_no) + ": " + e.what());
    }
  }
}

/// A token quoted for an error message, shortened so that one bad field stays one line.
inline std::string quoted(std::string_view tok) {
  std::string s = "'";
  for (const char c : tok.substr(0, 40)) s += (c >= ' ' && c <= '~') ? c : '?';
  return s + (tok.size() > 40 ? "...'" : "'");
}

/// Parses one decimal (or C99 hex) floating-point number; the whole token must be consumed
/// and the value finite. Throws InputError otherwise.
inline double parse_number(std::string_view tok) {
  // strtod needs a terminated string; numbers are short, so copy to a small buffer.
  char buf[128];
  if (tok.empty() || tok.size() >= sizeof buf ||
      !(tok[0] == '-' || tok[0] == '+' || tok[0] == '.' || (tok[0] >= '0' && tok[0] <= '9') ||
        tok[0] == 'n' || tok[0] == 'N' || tok[0] == 'i' || tok[0] == 'I'))
    throw InputError(quoted(tok) + " is not a number");
  tok.copy(buf, tok.size());
  buf[tok.size()] = '\0';
  char* end = nullptr;
  const double x = std::strtod(buf, &end);
  if (end != buf + tok.size() || end == buf) throw InputError(quoted(tok) + " is not a number");
  // Overflow gives inf, which is reported as such; underflow to a subnormal is kept.
  if (!std::isfinite(x)) throw InputError(quoted(tok) + " is not finite");
  return x;
}

}  // namespace rigid_convert
