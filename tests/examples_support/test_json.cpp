// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <edem_examples/json.hpp>
#include "../io/io_test_util.hpp"

using edem_examples::json_object;

namespace {
// Written as bytes so the test does not depend on the compiler's source charset.
const std::string e_acute = "\xC3\xA9";           // U+00E9
const std::string euro = "\xE2\x82\xAC";          // U+20AC
const std::string grinning = "\xF0\x9F\x98\x80";  // U+1F600 (4-byte UTF-8)
}  // namespace

TEST_CASE("io: json escapes strings per RFC 8259") {
  json_object o;
  o.set("s", std::string("q\"b\\s/\b\f\n\r\t") + std::string("\x01\x1f", 2) + "\x7f " + e_acute +
                 euro + grinning);
  const std::string expected = std::string(R"({"s":"q\"b\\s/\b\f\n\r\t\u0001\u001f)") + "\x7f " +
                               e_acute + euro + grinning + "\"}";
  CHECK(o.dump(0) == expected);

  json_object nul;
  nul.set("z", std::string("a\0b", 3));
  CHECK(nul.dump(0) == R"({"z":"a\u0000b"})");

  json_object k;
  k.set("we\"ird\nkey", 1);
  CHECK(k.dump(0) == R"({"we\"ird\nkey":1})");
}

TEST_CASE("io: json string literals stay strings") {
  json_object o;
  o.set("a", "text").set("b", std::string("str")).set("c", std::string_view("sv")).set("d", true);
  CHECK(o.dump(0) == R"({"a":"text","b":"str","c":"sv","d":true})");
}

TEST_CASE("io: json numbers round-trip and keep their type") {
  json_object o;
  o.set("tenth", 0.1)
      .set("tiny", 1e-300)
      .set("negzero", -0.0)
      .set("third", 1.0 / 3.0)
      .set("three", 3.0)
      .set("big", 1e21)
      .set("i", 42)
      .set("neg", -7L)
      .set("u64max", std::numeric_limits<std::uint64_t>::max())
      .set("i64min", std::numeric_limits<std::int64_t>::min())
      .set("size", std::size_t{12})
      .set("f", 0.5f);
  CHECK(
      o.dump(0) ==
      R"({"tenth":0.1,"tiny":1e-300,"negzero":-0.0,"third":0.3333333333333333,"three":3.0,"big":1e+21,)"
      R"("i":42,"neg":-7,"u64max":18446744073709551615,"i64min":-9223372036854775808,"size":12,"f":0.5})");
}

TEST_CASE("io: json refuses non-finite numbers / naming the key") {
  json_object o;
  try {
    o.set("peak_load", std::numeric_limits<double>::quiet_NaN());
    FAIL("expected std::domain_error");
  } catch (const std::domain_error& e) {
    CHECK(std::string(e.what()).find("peak_load") != std::string::npos);
  }
  CHECK_THROWS_AS(o.set("x", std::numeric_limits<double>::infinity()), std::domain_error);
  CHECK_THROWS_AS(o.set("x", -std::numeric_limits<double>::infinity()), std::domain_error);
  try {
    o.set("curve", std::vector<double>{1.0, 2.0, std::numeric_limits<double>::quiet_NaN()});
    FAIL("expected std::domain_error");
  } catch (const std::domain_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("curve") != std::string::npos);
    CHECK(msg.find("index 2") != std::string::npos);
  }
  CHECK(o.empty());  // nothing half-set
  o.set_null("peak_load");
  CHECK(o.dump(0) == R"({"peak_load":null})");
}

TEST_CASE("io: json rejects invalid UTF-8") {
  json_object o;
  CHECK_THROWS_AS(o.set("s", std::string("\xC3")), std::invalid_argument);          // truncated
  CHECK_THROWS_AS(o.set("s", std::string("\xC0\xAF")), std::invalid_argument);      // overlong '/'
  CHECK_THROWS_AS(o.set("s", std::string("\xED\xA0\x80")), std::invalid_argument);  // surrogate
  CHECK_THROWS_AS(o.set("s", std::string("\xF4\x90\x80\x80")),
                  std::invalid_argument);  // > U+10FFFF
  CHECK_THROWS_AS(o.set(std::string("\xFF"), 1), std::invalid_argument);
  CHECK_NOTHROW(o.set("s", e_acute + euro + grinning));
}

TEST_CASE("io: json keeps insertion order / replaces in place and pretty-prints") {
  json_object inner;
  inner.set("kind", "nail").set("d_mm", 2.8);
  json_object empty;
  json_object o;
  o.set("zeta", 1).set("alpha", 2).set("mid", inner).set("list", std::vector<double>{1.5, -2.0});
  o.set("names", std::vector<std::string>{"a", "b"})
      .set("none", empty)
      .set("no_values", std::vector<double>{});
  json_object n1;
  n1.set("id", 1);
  o.set("nails", std::vector<json_object>{n1, json_object{}});
  o.set("alpha", 20);  // replaced, keeps its position
  CHECK(o.size() == 8);
  CHECK(o.contains("mid"));
  CHECK_FALSE(o.contains("missing"));
  const std::string expected = R"({
  "zeta": 1,
  "alpha": 20,
  "mid": {
    "kind": "nail",
    "d_mm": 2.8
  },
  "list": [1.5, -2.0],
  "names": ["a", "b"],
  "none": {},
  "no_values": [],
  "nails": [
    {
      "id": 1
    },
    {}
  ]
})";
  CHECK(o.dump() == expected);
  CHECK(
      o.dump(0) ==
      R"({"zeta":1,"alpha":20,"mid":{"kind":"nail","d_mm":2.8},"list":[1.5,-2.0],"names":["a","b"],)"
      R"("none":{},"no_values":[],"nails":[{"id":1},{}]})");
  CHECK(json_object{}.dump() == "{}");

  // The nested copy is independent of later changes to the original.
  inner.set("kind", "screw");
  CHECK(o.dump(0).find("screw") == std::string::npos);
}

TEST_CASE("io: json save writes the document atomically with a final newline") {
  edem::io::test::temp_dir dir;
  json_object o;
  o.set("ok", true);
  o.save(dir / "summary.json");
  CHECK(edem::io::test::read_file(dir / "summary.json") == "{\n  \"ok\": true\n}\n");
  CHECK(dir.entries() == std::vector<std::string>{"summary.json"});
}
