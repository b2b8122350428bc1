// The strict JSON reader every file format uses (core/strict_json.hpp):
// each error names the file, the key path and the line; types, documented
// ranges and unknown keys are refused; absent members read as fallbacks.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"

namespace {

using predgait::InputError;
using predgait::JsonDocument;
using predgait::JsonValue;
using predgait::ValueRange;

const char* kText = R"({
  "speed": 1.2,
  "mesh": {
    "intervals": 1,
    "scheme": "radau3"
  },
  "objective": [
    {"goal": "slack"},
    {"goal": "muscle_activation",
     "weight": -1}
  ],
  "threads": 4294967300,
  "name": "",
  "flag": "yes",
  "pair": [2, 1]
})";

// The error `read` throws: its what(), line and element.
template <class F>
InputError refusal(F read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return InputError({}, "", "");
}

}  // namespace

TEST(StrictJson, ErrorsNameTheFileTheKeyPathAndTheLine) {
  const JsonDocument doc("p.json", kText, "problem file");
  const JsonValue root = doc.root();
  const InputError weight =
      refusal([&] { root["objective"][1].number("weight", 1.0, ValueRange::notNegative()); });
  EXPECT_EQ(std::string(weight.what()), "p.json:10: <\"objective[1].weight\">: must not be negative, not -1");
  const InputError intervals =
      refusal([&] { root.object("mesh").wholeNumber("intervals", 50, ValueRange::between(2, 100000, "mesh intervals")); });
  EXPECT_EQ(std::string(intervals.what()),
            "p.json:4: <\"mesh.intervals\">: is 1; mesh intervals must be at least 2 and at most 100000");
  // A whole number beyond an int does not wrap.
  EXPECT_EQ(refusal([&] { root.wholeNumber("threads", 0); }).message(), "is 4294967300, out of range");
  // An absent member: the line of the object it is missing from.
  const InputError missing = refusal([&] { root["objective"][0].required("weight"); });
  EXPECT_EQ(missing.where().line, 8);
  EXPECT_EQ(missing.element(), "\"objective[0].weight\"");
  EXPECT_EQ(refusal([&] { root.object("mesh").allowOnly({"intervals"}); }).element(), "\"mesh.scheme\"");
  EXPECT_EQ(refusal([&] { root.object("mesh").allowOnly({"intervals"}); }).message(), "unknown key (a typo?)");
  EXPECT_EQ(refusal([&] { root.object("mesh").allowOnly({"intervals"}); }).where().line, 5);
  // The whole document where no key is at fault.
  EXPECT_EQ(refusal([&] { root.fail("two runs are named a"); }).element(), "problem file");
}

TEST(StrictJson, TypesAreChecked) {
  const JsonDocument doc("p.json", kText, "problem file");
  const JsonValue root = doc.root();
  EXPECT_EQ(refusal([&] { root.wholeNumber("speed", 0); }).message(), "must be a whole number");
  EXPECT_EQ(refusal([&] { root.number("name", 0.0); }).message(), "must be a finite number");
  EXPECT_EQ(refusal([&] { root["name"].name(); }).message(), "must be a non-empty string");
  EXPECT_EQ(refusal([&] { root.flag("flag", false); }).message(), "must be true or false");
  EXPECT_EQ(refusal([&] { root["pair"].bounds(); }).message(), "lower bound above upper bound");
  EXPECT_EQ(refusal([&] { root["objective"].names(); }).message(), "must be a list of non-empty strings");
  EXPECT_EQ(refusal([&] { root.object("speed"); }).message(), "must be an object");
  EXPECT_EQ(refusal([&] { root.object("mesh").choice("scheme", "radau3", {"trapezoidal", "hermite"}); }).message(),
            "must be \"trapezoidal\" or \"hermite\", not \"radau3\"");
  // Absent members read as their fallbacks, absent objects as empty ones.
  EXPECT_EQ(root.number("absent", 2.5), 2.5);
  EXPECT_EQ(root.object("absent").wholeNumber("intervals", 7), 7);
  EXPECT_TRUE(root.object("absent").keys().empty());
  EXPECT_EQ(root.object("mesh").text("scheme", ""), "radau3");
  // "comment" is allowed in every object.
  const JsonDocument commented("c.json", R"({"comment": "why", "a": 1})", "study file");
  commented.root().allowOnly({"a"});
}

TEST(StrictJson, DuplicateKeysOverflowAndBrokenJsonAreRefused) {
  const InputError twice = refusal([] { JsonDocument("d.json", R"({"mesh": {"intervals": 4, "intervals": 8}})", "problem file"); });
  EXPECT_EQ(twice.element(), "\"mesh.intervals\"");
  EXPECT_NE(twice.message().find("appears twice"), std::string::npos);
  const InputError huge = refusal([] { JsonDocument("o.json", R"({"a": [1, {"b": 1e999}]})", "problem file"); });
  EXPECT_EQ(huge.element(), "\"a[1].b\"");
  const InputError broken = refusal([] { JsonDocument("b.json", "{\n  \"a\": 1,,\n}", "study file"); });
  EXPECT_EQ(broken.element(), "study file");
  EXPECT_EQ(broken.where().line, 2);
}

TEST(StrictJson, TextComposedInMemoryHasNoLines) {
  const JsonDocument doc("study.json (run a)", kText, "problem file", false);
  EXPECT_EQ(refusal([&] { doc.root()["objective"][1].number("weight", 1.0, ValueRange::notNegative()); }).where().line, 0);
}

TEST(StrictJson, LinesFollowEscapedKeysAndNestedLists) {
  const JsonDocument doc("e.json", "{\"a\\u0062\": [[1,\n 2], {\"c\":\n \"x\\\"}\"}],\n\"d\": true}", "problem file");
  const JsonValue ab = doc.root()["ab"];
  ASSERT_TRUE(ab.exists());
  EXPECT_EQ(ab[1].location().line, 2);
  EXPECT_EQ(ab[1]["c"].location().line, 2);
  EXPECT_EQ(doc.root()["d"].location().line, 4);
}

TEST(ValueRange, SaysWhatItRequires) {
  EXPECT_EQ(ValueRange::positive().requirement(), "must be positive");
  EXPECT_EQ(ValueRange::notNegative().requirement(), "must not be negative");
  EXPECT_EQ(ValueRange::between(0, 256).requirement(), "must be at least 0 and at most 256");
  EXPECT_EQ(ValueRange::between(0.5, 1e6, "samples").refusal(0.25), "is 0.25; samples must be at least 0.5 and at most 1000000");
  EXPECT_FALSE(ValueRange::any().contains(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(ValueRange::any().contains(-1e300));
}
