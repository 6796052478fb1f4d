// The fault names (pure CPU): the reference's hypothesis names where they mean the same.
#include <gtest/gtest.h>

#include <stdexcept>

#include "truelight/raster_gl/fault.hpp"

namespace truelight::raster_gl {
namespace {

TEST(FaultTest, NamesParseBack) {
  for (const std::string& name : faultNames()) {
    if (name == "cel-levels-N") continue;
    EXPECT_NO_THROW(parseFault(name)) << name;
  }
  EXPECT_EQ(parseFault("").kind, FaultKind::None);
  EXPECT_EQ(parseFault("none").kind, FaultKind::None);
  EXPECT_EQ(parseFault("no-normal-matrix").kind, FaultKind::NoNormalMatrix);
  const Fault cel = parseFault("cel-levels-3");
  EXPECT_EQ(cel.kind, FaultKind::CelLevels);
  EXPECT_EQ(cel.celLevels, 3);
}

TEST(FaultTest, UnknownNamesAreRefusedWithTheList) {
  for (const char* bad :
       {"normal-matrix", "cel-levels-", "cel-levels-0", "cel-levels-x", "Glass"}) {
    try {
      parseFault(bad);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("glass-unsorted"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace truelight::raster_gl
