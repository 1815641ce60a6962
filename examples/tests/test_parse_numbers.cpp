// Unit test of the example tools' number parser (no Eigen: compiles in a moment).
#include <cstdio>
#include <string>
#include <vector>

#include "../parse_numbers.hpp"

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("FAIL: %s\n", what.c_str());
  }
}

/// The message of parse_number(tok), or "" if it parses.
std::string error_of(const std::string& tok) {
  try {
    rigid_convert::parse_number(tok);
  } catch (const rigid_convert::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

int main() {
  using rigid_convert::parse_number;
  expect(parse_number("1") == 1.0, "1");
  expect(parse_number("-2.5e-3") == -2.5e-3, "-2.5e-3");
  expect(parse_number("+.5") == 0.5, "+.5");
  expect(parse_number("0.1") == 0.1, "0.1 to nearest");
  expect(parse_number("4.9406564584124654e-324") > 0, "smallest subnormal kept");
  for (const char* bad : {"", "x", "1x", "1e", "--1", "1.2.3", " 1", "\v1", "0,5", "e5"})
    expect(error_of(bad).find("is not a number") != std::string::npos,
           std::string("not a number: '") + bad + "'");
  for (const char* bad : {"nan", "NaN", "-inf", "inf", "1e999", "-1e400"})
    expect(error_of(bad).find("is not finite") != std::string::npos,
           std::string("not finite: ") + bad);
  const std::string long_token(500, '1');
  const std::string msg = error_of(long_token);
  expect(!msg.empty() && msg.size() < 80, "a long token gives a short message: " + msg);

  std::vector<std::string_view> f;
  rigid_convert::split_fields(" 1, 2,,3\t4\r", f);
  expect(f.size() == 4 && f[0] == "1" && f[2] == "3" && f[3] == "4", "split_fields");
  rigid_convert::split_fields(" ,\t ", f);
  expect(f.empty(), "split_fields of separators only");

  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
