// Tests of the tools' points CSV reader (server/src/points_csv.cc).
#include "rw/server/points_csv.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace rw::server {
namespace {

constexpr double kR = 8.18;  // UH-60A rotor radius (m), config/aircraft/UH-60A.yaml.


bool Read(const std::string& text, Eigen::Matrix3Xd* p, std::string* error) {
  std::istringstream in(text);
  const core::Status s = ReadPointsCsv(in, "pts.csv", p);
  *error = s.message();
  return s.ok();
}

TEST(PointsCsvTest, CommentsBlankLinesWhiteSpaceAndCrlf) {
  Eigen::Matrix3Xd p;
  std::string error;
  ASSERT_TRUE(Read("# a comment\n\n x , y ,z\r\n1,2,3\r\n  # indented comment\n\n-4.5, 5e-1 ,6\n",
                   &p, &error))
      << error;
  ASSERT_EQ(p.cols(), 2);
  EXPECT_EQ(p.col(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.col(1), Eigen::Vector3d(-4.5, 0.5, 6));
}

TEST(PointsCsvTest, ErrorsNameTheLine) {
  Eigen::Matrix3Xd p;
  std::string e;
  EXPECT_FALSE(Read("x,y\n1,2\n", &p, &e));
  EXPECT_EQ(e, "pts.csv:1: expected the header \"x,y,z\", got \"x,y\"");
  EXPECT_FALSE(Read("# c\n1,2,3\n", &p, &e));  // Data where the header belongs.
  EXPECT_EQ(e, "pts.csv:2: expected the header \"x,y,z\", got \"1,2,3\"");
  EXPECT_FALSE(Read("x,y,z\n1,2,3\n# c\n1,2,3,4\n", &p, &e));
  EXPECT_EQ(e, "pts.csv:4: expected 3 comma-separated numbers x,y,z, got 4 fields in \"1,2,3,4\"");
  EXPECT_FALSE(Read("x,y,z\n1,abc,3\n", &p, &e));
  EXPECT_EQ(e, "pts.csv:2: y \"abc\" is not a number");
  EXPECT_FALSE(Read("x,y,z\n1,2,nan\n", &p, &e));
  EXPECT_EQ(e, "pts.csv:2: z \"nan\" is not a finite number");
  EXPECT_FALSE(Read("x,y,z\n,2,3\n", &p, &e));
  EXPECT_EQ(e, "pts.csv:2: x is empty");
  EXPECT_FALSE(Read("x,y,z\n# only comments\n\n", &p, &e));
  EXPECT_EQ(e, "pts.csv: no points after the header");
  EXPECT_FALSE(Read("\n# nothing\n", &p, &e));
  EXPECT_NE(e.find("pts.csv: empty points file"), std::string::npos);
}

TEST(PointsCsvTest, ShippedExampleFileReads) {
  Eigen::Matrix3Xd p;
  std::string error;
  const core::Status s =
      ReadPointsFile(std::string(RW_SOURCE_DIR) + "/config/points/uh60a_outwash_profile.csv", &p);
  ASSERT_TRUE(s.ok()) << s.message();
  // The radial profile reaches 5 R (41 m) at 1 m and 0.5 m height.
  EXPECT_GE(p.row(0).maxCoeff(), 5.0 * kR - 0.1);
  EXPECT_GE(p.cols(), 40);
  EXPECT_GT(p.row(2).minCoeff(), 0.0);
}

}  // namespace
}  // namespace rw::server
