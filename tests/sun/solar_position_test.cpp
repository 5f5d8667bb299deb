// Solar position against published values: NREL SPA's reference case
// (Reda & Andreas 2004, NREL/TP-560-34302, table A5.1) and the June solstice.
#include "engine/sun/solar_position.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skyglass::sun {
namespace {

TEST(SolarPosition, MatchesThePublishedSpaReferenceCaseWithin005Degrees) {
  // 2003-10-17 12:30:30 local time (UTC-7), Golden CO, 820 mbar, 11 °C.
  const UtcTime t = parse_iso8601("2003-10-17T12:30:30-07:00");
  Observer golden{39.742476, -105.1786, 820.0, 11.0};
  const SolarPosition p = solar_position(t, golden);
  EXPECT_NEAR(90.0 - p.apparent_elevation_deg, 50.111622, 0.05);  // published topocentric zenith
  EXPECT_NEAR(p.elevation_deg, 39.872046, 0.05);                 // published geometric elevation e0
  EXPECT_NEAR(p.azimuth_deg, 194.340241, 0.05);
}

TEST(SolarPosition, DeclinationAtTheJuneSolsticeIsTheObliquity) {
  // 2021 June solstice: 2021-06-21 03:32 UTC; obliquity of the ecliptic 23.4367°.
  const SolarPosition p = solar_position(parse_iso8601("2021-06-21T03:32:00Z"), Observer{0.0, 0.0});
  EXPECT_NEAR(p.declination_deg, 23.4367, 0.01);
}

TEST(SolarPosition, NoonSunIsDueSouthInTheNorthernHemisphere) {
  // Greenwich-ish, near solar noon: the azimuth passes 180° and the sun is high.
  const SolarPosition before = solar_position(parse_iso8601("2024-06-21T11:50:00Z"), Observer{51.48, 0.0});
  const SolarPosition after = solar_position(parse_iso8601("2024-06-21T12:10:00Z"), Observer{51.48, 0.0});
  EXPECT_LT(before.azimuth_deg, 180.0);
  EXPECT_GT(after.azimuth_deg, 180.0);
  EXPECT_NEAR(before.elevation_deg, 90.0 - 51.48 + 23.44, 0.5);
}

TEST(SolarPosition, MidnightSunIsBelowTheHorizonAndRefractionVanishesThere) {
  const SolarPosition p = solar_position(parse_iso8601("2024-12-21T00:00:00Z"), Observer{48.0, 11.0});
  EXPECT_LT(p.elevation_deg, -30.0);
  EXPECT_DOUBLE_EQ(p.apparent_elevation_deg, p.elevation_deg);
}

TEST(SolarPosition, ParsesOffsetsAcrossDayBoundaries) {
  const UtcTime t = parse_iso8601("2024-01-01T01:30+02:00");
  EXPECT_EQ(t.year, 2023);
  EXPECT_EQ(t.month, 12);
  EXPECT_EQ(t.day, 31);
  EXPECT_EQ(t.hour, 23);
  EXPECT_EQ(t.minute, 30);
  const UtcTime leap = parse_iso8601("2024-02-28T23:00:00-02:00");
  EXPECT_EQ(leap.month, 2);
  EXPECT_EQ(leap.day, 29);
}

TEST(SolarPosition, RejectsBadInputWithAMessage) {
  EXPECT_THROW(parse_iso8601("yesterday"), std::invalid_argument);
  EXPECT_THROW(parse_iso8601("2024-06-21T12:00"), std::invalid_argument);  // no time zone
  EXPECT_THROW(parse_iso8601("2024-02-30T12:00Z"), std::invalid_argument);
  EXPECT_THROW(parse_iso8601("2024-06-21T12:00Zjunk"), std::invalid_argument);
  EXPECT_THROW(solar_position(UtcTime{}, Observer{91.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(solar_position(UtcTime{}, Observer{0.0, 200.0}), std::invalid_argument);
}

TEST(SolarPosition, DirectionFollowsTheDocumentedAxes) {
  const glm::vec3 up = sun_direction(90.0, 0.0);
  EXPECT_NEAR(up.y, 1.0f, 1e-6f);
  const glm::vec3 north = sun_direction(0.0, 0.0);
  EXPECT_NEAR(north.z, -1.0f, 1e-6f);
  const glm::vec3 east = sun_direction(0.0, 90.0);
  EXPECT_NEAR(east.x, 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(sun_direction(23.0, 211.0)), 1.0f, 1e-6f);
}

TEST(SolarPosition, LocalTimeIsTheIsoTimeWithItsUtcOffset) {
  const Observer munich{48.14, 11.58};
  const auto expect_same = [&](double offset_h, const char* zone) {
    const SolarPosition p = solar_position(parse_iso8601(std::string("2024-06-21T10:30") + zone), munich);
    const glm::vec3 want = sun_direction(p.apparent_elevation_deg, p.azimuth_deg);
    const glm::vec3 got = sun_direction_at_local_time("2024-06-21", "10:30", offset_h, munich);
    EXPECT_LT(glm::length(got - want), 1e-6f) << zone;
  };
  expect_same(2.0, "+02:00");
  expect_same(-3.5, "-03:30");
  expect_same(0.0, "+00:00");
  // The same instant in two zones is the same sun.
  const glm::vec3 utc = sun_direction_at_local_time("2024-06-21", "08:30", 0.0, munich);
  const glm::vec3 cest = sun_direction_at_local_time("2024-06-21", "10:30", 2.0, munich);
  EXPECT_LT(glm::length(utc - cest), 1e-6f);
  EXPECT_THROW(sun_direction_at_local_time("2024-06-31", "10:30", 2.0, munich), std::invalid_argument);
}

}  // namespace
}  // namespace skyglass::sun
