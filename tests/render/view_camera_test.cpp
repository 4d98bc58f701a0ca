#include "render/view_camera.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace radbake::render {
namespace {

// The message of the std::invalid_argument that `f` throws ("" when it throws nothing).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParseCamera, ReadsTenNumbers) {
  const ViewCamera c = parse_camera("278, 273, -800, 278,273,0, 0,1,0, 39.3");
  EXPECT_EQ(c.eye, glm::dvec3(278, 273, -800));
  EXPECT_EQ(c.target, glm::dvec3(278, 273, 0));
  EXPECT_EQ(c.up, glm::dvec3(0, 1, 0));
  EXPECT_EQ(c.vertical_fov_degrees, 39.3);
}

TEST(ParseCamera, RoundTripsThroughToString) {
  const ViewCamera c{{0.1, -2.5e-3, 1e6}, {1.0 / 3.0, 2, 3}, {0, 0, 1}, 12.345678901234567};
  const ViewCamera back = parse_camera(to_string(c));
  EXPECT_EQ(back.eye, c.eye);
  EXPECT_EQ(back.target, c.target);
  EXPECT_EQ(back.up, c.up);
  EXPECT_EQ(back.vertical_fov_degrees, c.vertical_fov_degrees);
}

TEST(ParseCamera, NamesTheFieldThatIsNotANumber) {
  const std::string e = error_of([] { parse_camera("0,0,5,0,zero,0,0,1,0,45"); });
  EXPECT_NE(e.find("--camera \"0,0,5,0,zero,0,0,1,0,45\""), std::string::npos) << e;
  EXPECT_NE(e.find("field 5 (target y) is \"zero\""), std::string::npos) << e;
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0,"); }).find("field 10 (fov (degrees)) is \"\""), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0,45x"); }).find("field 10"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0,nan"); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,inf,0,0,0,0,1,0,45"); }).find("field 3 (eye z)"), std::string::npos);
}

TEST(ParseCamera, CountsTheNumbers) {
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0"); }).find("expected 10 comma-separated numbers"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0"); }).find("got 9"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,5,0,0,0,0,1,0,45,1"); }).find("more than 10 numbers"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera(""); }).find("field 1 (eye x)"), std::string::npos);
}

TEST(ParseCamera, RefusesCamerasThatCannotLook) {
  EXPECT_NE(error_of([] { parse_camera("1,2,3,1,2,3,0,1,0,45"); }).find("the eye and the target are the same point"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,0,0,5,0,0,1,0,45"); }).find("up vector lies along the view direction"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,0,0,0,-1,0,0,0,45"); }).find("up vector has length zero"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,0,0,0,-1,0,1,0,0"); }).find("strictly between 0 and 180"), std::string::npos);
  EXPECT_NE(error_of([] { parse_camera("0,0,0,0,0,-1,0,1,0,180"); }).find("strictly between 0 and 180"), std::string::npos);
  EXPECT_EQ(error_of([] { parse_camera("0,0,0,0,0,-1,0,1,0,179.9"); }), "");
}

}  // namespace
}  // namespace radbake::render
