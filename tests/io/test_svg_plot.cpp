// The heat map's colour scales: sequential (white to dark red) and
// diverging (dark blue, white at the middle, dark red), the one signed
// values such as PC1 loadings need.
#include <gtest/gtest.h>

#include <string>

#include "predgait/io/svg_plot.hpp"

using namespace predgait;

namespace {
int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

svg::HeatMap signedRow(bool diverging) {
  svg::HeatMap map;
  map.title = "loadings";
  map.rowLabels = {"run"};
  map.columnLabels = {"a", "b", "c"};
  map.values.resize(1, 3);
  map.values << -1.0, 0.0, 1.0;
  map.minValue = -1.0;
  map.maxValue = 1.0;
  map.diverging = diverging;
  return map;
}
}  // namespace

TEST(SvgHeatMap, DivergingScaleIsBlueWhiteRedAndSequentialIsWhiteToRed) {
  const std::string diverging = svg::renderHeatMap(signedRow(true));
  // Each cell once; the colour bar repeats the ends.
  EXPECT_GE(count(diverging, "fill=\"rgb(10,10,155)\""), 1) << "min: dark blue";
  EXPECT_GE(count(diverging, "fill=\"rgb(155,10,10)\""), 1) << "max: dark red";
  EXPECT_GE(count(diverging, "fill=\"rgb(255,255,255)\""), 1) << "zero: white";
  const std::string sequential = svg::renderHeatMap(signedRow(false));
  EXPECT_EQ(count(sequential, "rgb(10,10,155)"), 0);
  EXPECT_GE(count(sequential, "fill=\"rgb(255,255,255)\""), 1) << "min: white";
  EXPECT_GE(count(sequential, "fill=\"rgb(155,10,10)\""), 1) << "max: dark red";
  for (const char* label : {">a<", ">b<", ">c<", ">run<", ">loadings<"}) EXPECT_NE(sequential.find(label), std::string::npos) << label;
}
