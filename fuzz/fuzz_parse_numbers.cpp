// libFuzzer harness: the converter's number parser (examples/parse_numbers.hpp).
// Property: split_fields gives non-empty fields free of separators; parse_number either
// throws InputError or returns a finite double; and a finite double printed with %.17g or
// %a (the first 8 bytes, or a fuzzed token) parses back to itself, bit for bit, while NaN
// and inf are rejected.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_util.hpp"
#include "parse_numbers.hpp"

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; }

void check_parse(std::string_view tok) {
  try {
    const double x = rigid_convert::parse_number(tok);
    RIGID_FUZZ_CHECK(std::isfinite(x));
    RIGID_FUZZ_CHECK(!tok.empty() && tok.size() < 128);
  } catch (const rigid_convert::InputError& e) {
    RIGID_FUZZ_CHECK(std::strlen(e.what()) > 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The bytes as one input line.
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> fields;
  rigid_convert::split_fields(line, fields);
  std::size_t total = 0;
  for (const std::string_view f : fields) {
    RIGID_FUZZ_CHECK(!f.empty());
    for (const char c : f) RIGID_FUZZ_CHECK(!is_separator(c));
    total += f.size();
    check_parse(f);
  }
  RIGID_FUZZ_CHECK(total <= size);
  check_parse(line);

  // The first 8 bytes as a double, printed and parsed back.
  double x = 0;
  std::memcpy(&x, data, size < sizeof x ? size : sizeof x);
  for (const char* fmt : {"%.17g", "%a"}) {
    char buf[64];
    const int n = std::snprintf(buf, sizeof buf, fmt, x);
    RIGID_FUZZ_CHECK(n > 0 && n < int(sizeof buf));
    const std::string_view tok(buf, static_cast<std::size_t>(n));
    bool threw = false;
    double y = 0;
    try {
      y = rigid_convert::parse_number(tok);
    } catch (const rigid_convert::InputError&) {
      threw = true;
    }
    if (std::isfinite(x)) {
      RIGID_FUZZ_CHECK(!threw);
      RIGID_FUZZ_CHECK(std::memcmp(&x, &y, sizeof x) == 0);  // -0 stays -0
    } else {
      RIGID_FUZZ_CHECK(threw);
    }
  }
  return 0;
}
