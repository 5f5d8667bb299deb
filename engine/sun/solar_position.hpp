#pragma once
// Where the sun is, for a date/time and a place: the NOAA Solar Calculator
// algorithm (after Meeus, "Astronomical Algorithms"), accurate to about 0.01°
// for years 1800-2100, plus the refraction model of NREL's SPA (Reda & Andreas
// 2004) so apparent positions can include pressure and temperature.
#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace skyglass::sun {

/// A UTC instant, broken down (no leap seconds).
struct UtcTime {
  int year = 2000, month = 1, day = 1;
  int hour = 12, minute = 0;
  double second = 0.0;
};

/// Parses ISO 8601 "YYYY-MM-DDThh:mm[:ss[.fff]]" with "Z" or a "+hh:mm"/"-hh:mm"
/// offset (converted to UTC). Throws std::invalid_argument naming the text.
UtcTime parse_iso8601(const std::string& text);

struct Observer {
  double latitude_deg = 0.0;    ///< north positive
  double longitude_deg = 0.0;   ///< east positive
  double pressure_mbar = 1010.0;  ///< for refraction
  double temperature_c = 10.0;    ///< for refraction
};

struct SolarPosition {
  double elevation_deg = 0.0;           ///< geometric (no refraction)
  double apparent_elevation_deg = 0.0;  ///< with atmospheric refraction (what a camera sees)
  double azimuth_deg = 0.0;             ///< clockwise from true north, [0, 360)
  double declination_deg = 0.0;
  double equation_of_time_min = 0.0;
};

/// Throws std::invalid_argument for a latitude outside [-90, 90], a longitude
/// outside [-180, 180] or an invalid date.
SolarPosition solar_position(const UtcTime& time, const Observer& observer);

/// Unit vector towards the sun in Skyglass world space: +Y up, north = -Z,
/// east = +X (glTF's right-handed frame seen from above with north at the top).
glm::vec3 sun_direction(double elevation_deg, double azimuth_deg);

/// The direction towards the sun (apparent elevation, as sun_direction()) at a
/// local date ("YYYY-MM-DD") and time ("HH:MM" or "HH:MM:SS") `utc_offset_hours`
/// ahead of UTC, seen from `observer`. std::invalid_argument for a bad date or time.
glm::vec3 sun_direction_at_local_time(const std::string& date, const std::string& time, double utc_offset_hours,
                                      const Observer& observer);

}  // namespace skyglass::sun
