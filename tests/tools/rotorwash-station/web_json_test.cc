// rotorwash-station's web JSON (web_json.cc): strings from the wire are
// escaped so that any bytes a station sent stay inside their JSON string (and
// cannot close the page's <script>), non-finite numbers become null, and the
// grid is sent only when asked for.
#include "web_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace rw::station {
namespace {

TEST(WebJson, EscapesStrings) {
  EXPECT_EQ(JsonString("box1"), "\"box1\"");
  EXPECT_EQ(JsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(JsonString(std::string("x\n\x01y", 4)), "\"x\\u000a\\u0001y\"");
  EXPECT_EQ(JsonString("</script>"), "\"\\u003c/script>\"");
  EXPECT_EQ(JsonString("\xc3\xa9t\xc3\xa9"), "\"\xc3\xa9t\xc3\xa9\"");  // Valid UTF-8 passes.
  EXPECT_EQ(JsonString("bad\xff\xc3"), "\"bad\\ufffd\\ufffd\"");       // Stray bytes do not.
}

TEST(WebJson, SnapshotNumbersAndGrid) {
  LiveSnapshot s;
  s.version = 7;
  s.grid_version = 2;
  auto g = std::make_shared<LiveGrid>();
  g->site_id = "deck";
  g->nx = 2;
  g->ny = 1;
  g->index = {0, 3};
  s.grid = g;
  LiveObject o;
  o.id = "crate\"1";
  o.position = {std::numeric_limits<double>::quiet_NaN(), 1.5, -std::numeric_limits<double>::infinity()};
  s.objects[o.id] = o;
  const std::string without = SnapshotJson(s, false);
  EXPECT_EQ(without.find("\"grid\":"), std::string::npos);
  EXPECT_NE(without.find("\"grid_version\":2"), std::string::npos);
  EXPECT_NE(without.find("{\"id\":\"crate\\\"1\",\"p\":[null,1.5,null]"), std::string::npos) << without;
  const std::string with = SnapshotJson(s, true);
  EXPECT_NE(with.find("\"nx\":2,\"ny\":1,\"index\":\"03\""), std::string::npos) << with;
  EXPECT_NE(with.find("\"status\":null"), std::string::npos);
}

TEST(WebJson, Colors) {
  EXPECT_EQ(HazardColorsJson().substr(0, 44), "[{\"index\":0,\"name\":\"none\",\"hex\":\"#2e7d32\"},{");
}

}  // namespace
}  // namespace rw::station
