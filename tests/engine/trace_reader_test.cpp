// engine/trace/trace_reader: a record written by engine/trace/trace.hpp read back field by field,
// each value as written, strings decoded; anything that is not one flat JSON object refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/trace/trace.hpp"
#include "engine/trace/trace_reader.hpp"

namespace osm {
namespace {

TEST(TraceReader, ARecordAsWrittenReadsBackFieldByField) {
  std::string line = "{\"t\":7,\"ev\":\"demo\"";  // as engine/trace/trace.cpp begins a record
  const std::vector<std::uint32_t> bound{9, 12};
  FieldWriter(line)
      .ids("bind", bound)
      .flag("ok", true)
      .value("value", Vector{1.5, 2})
      .str("s", "a\"b\n\xc3\xa9")
      .real("x", 0.1)
      .num("n", -2);
  line += "}\n";
  const std::optional<TraceRecord> r = TraceRecord::parse(line);
  ASSERT_TRUE(r.has_value()) << line;
  EXPECT_EQ(r->tick(), 7);
  EXPECT_EQ(r->kind(), "demo");
  EXPECT_EQ(r->integer("n"), -2);
  EXPECT_EQ(r->raw("x"), "0.1");
  EXPECT_EQ(r->text("s"), "a\"b\n\xc3\xa9");
  EXPECT_EQ(r->raw("s"), "\"a\\\"b\\n\xc3\xa9\"");
  EXPECT_EQ(r->raw("value"), "[1.5,2]");
  EXPECT_EQ(r->raw("bind"), "[9,12]");
  EXPECT_EQ(r->raw("ok"), "true");
  EXPECT_FALSE(r->raw("missing").has_value());
  EXPECT_FALSE(r->text("n").has_value()) << "a number is no string";
  ASSERT_EQ(r->fields().size(), 8u);
  EXPECT_EQ(r->fields()[2].key, "bind");
  // The views point into the line read.
  EXPECT_GE(r->raw("value")->data(), line.data());
  EXPECT_LT(r->raw("value")->data(), line.data() + line.size());
}

TEST(TraceReader, SpacesEscapesAndEmptyArraysAreRead) {
  const auto r = TraceRecord::parse(
      " { \"t\" : 3 , \"ev\" : \"x\" , \"u\" : \"\\u00e9\\u20ac\" , \"e\" : [ ] , \"z\" : null "
      "}\n");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->tick(), 3);
  EXPECT_EQ(r->text("u"), "\xc3\xa9\xe2\x82\xac");
  EXPECT_EQ(r->raw("e"), "[ ]");
  EXPECT_EQ(r->raw("z"), "null");
  EXPECT_EQ(json_string("\"a\\tb\""), "a\tb");
  EXPECT_FALSE(json_string("\"open").has_value());
  EXPECT_FALSE(json_string("12").has_value());
}

TEST(TraceReader, WhatIsNotOneFlatJsonObjectIsRefused) {
  for (const char* bad :
       {"", "{", "[1,2]", "{\"t\":1", "{\"t\":1}}", "{\"t\":1} x", "{\"t\":{\"nested\":1}}",
        "{\"t\":[[1]]}", "{\"t\":[{\"a\":1}]}", "{\"s\":\"unterminated}", "{\"t\":tru}",
        "{\"t\":1,}", "{t:1}", "{\"s\":\"\\q\"}"}) {
    EXPECT_FALSE(TraceRecord::parse(bad).has_value()) << bad;
  }
  EXPECT_TRUE(TraceRecord::parse("{}").has_value());
}

}  // namespace
}  // namespace osm
