#include "engine/sun/solar_position.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace skyglass::sun {
namespace {

constexpr double k_pi = std::numbers::pi;
double rad(double deg) { return deg * k_pi / 180.0; }
double deg(double r) { return r * 180.0 / k_pi; }
double wrap360(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int days_in_month(int y, int m) {
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : days[m - 1];
}

void check_time(const UtcTime& t) {
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > days_in_month(t.year, t.month) || t.hour < 0 ||
      t.hour > 23 || t.minute < 0 || t.minute > 59 || t.second < 0.0 || t.second >= 61.0)
    throw std::invalid_argument("invalid date/time " + std::to_string(t.year) + "-" + std::to_string(t.month) + "-" +
                                std::to_string(t.day) + " " + std::to_string(t.hour) + ":" + std::to_string(t.minute));
}

// Julian day of a Gregorian calendar instant (Meeus, chapter 7).
double julian_day(const UtcTime& t) {
  int y = t.year, m = t.month;
  if (m <= 2) {
    y -= 1;
    m += 12;
  }
  const int a = y / 100;
  const int b = 2 - a + a / 4;
  const double day_fraction = (t.hour + (t.minute + t.second / 60.0) / 60.0) / 24.0;
  return std::floor(365.25 * (y + 4716)) + std::floor(30.6001 * (m + 1)) + t.day + day_fraction + b - 1524.5;
}

// SPA's refraction (Reda & Andreas 2004, eq. 42), zero when the sun is far below the horizon.
double refraction_deg(double elevation, double pressure_mbar, double temperature_c) {
  if (elevation < -1.0) return 0.0;
  return (pressure_mbar / 1010.0) * (283.0 / (273.0 + temperature_c)) * 1.02 /
         (60.0 * std::tan(rad(elevation + 10.3 / (elevation + 5.11))));
}

}  // namespace

UtcTime parse_iso8601(const std::string& text) {
  UtcTime t;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d%n", &t.year, &t.month, &t.day, &t.hour, &t.minute, &consumed) != 5)
    throw std::invalid_argument("'" + text + "' is not an ISO 8601 time like 2024-06-21T12:00:00Z");
  size_t pos = static_cast<size_t>(consumed);
  if (pos < text.size() && text[pos] == ':') {
    size_t used = 0;
    try {
      t.second = std::stod(text.substr(pos + 1), &used);
    } catch (const std::exception&) {
      throw std::invalid_argument("'" + text + "': bad seconds");
    }
    pos += 1 + used;
  }
  int offset_min = 0;
  if (pos < text.size() && (text[pos] == 'Z' || text[pos] == 'z')) {
    ++pos;
  } else if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
    int oh = 0, om = 0;
    if (std::sscanf(text.c_str() + pos + 1, "%2d:%2d", &oh, &om) != 2 || oh > 14 || om > 59)
      throw std::invalid_argument("'" + text + "': bad UTC offset (use +hh:mm)");
    offset_min = (text[pos] == '+' ? 1 : -1) * (oh * 60 + om);
    pos += 6;
  } else {
    throw std::invalid_argument("'" + text + "': give the time zone (Z or +hh:mm); Skyglass does not guess it");
  }
  if (pos != text.size()) throw std::invalid_argument("'" + text + "': unexpected text after the time");
  check_time(t);
  // Convert local time to UTC by shifting minutes, carrying across days.
  int minutes = t.hour * 60 + t.minute - offset_min;
  while (minutes < 0) {
    minutes += 1440;
    if (--t.day < 1) {
      if (--t.month < 1) {
        t.month = 12;
        --t.year;
      }
      t.day = days_in_month(t.year, t.month);
    }
  }
  while (minutes >= 1440) {
    minutes -= 1440;
    if (++t.day > days_in_month(t.year, t.month)) {
      t.day = 1;
      if (++t.month > 12) {
        t.month = 1;
        ++t.year;
      }
    }
  }
  t.hour = minutes / 60;
  t.minute = minutes % 60;
  return t;
}

SolarPosition solar_position(const UtcTime& time, const Observer& obs) {
  check_time(time);
  if (!(obs.latitude_deg >= -90.0 && obs.latitude_deg <= 90.0))
    throw std::invalid_argument("latitude must be in [-90, 90] degrees, got " + std::to_string(obs.latitude_deg));
  if (!(obs.longitude_deg >= -180.0 && obs.longitude_deg <= 180.0))
    throw std::invalid_argument("longitude must be in [-180, 180] degrees, got " + std::to_string(obs.longitude_deg));

  // NOAA Solar Calculator, step by step (Julian century from J2000.0).
  const double jc = (julian_day(time) - 2451545.0) / 36525.0;
  const double mean_long = wrap360(280.46646 + jc * (36000.76983 + jc * 0.0003032));
  const double mean_anom = 357.52911 + jc * (35999.05029 - 0.0001537 * jc);
  const double ecc = 0.016708634 - jc * (0.000042037 + 0.0000001267 * jc);
  const double center = std::sin(rad(mean_anom)) * (1.914602 - jc * (0.004817 + 0.000014 * jc)) +
                        std::sin(rad(2 * mean_anom)) * (0.019993 - 0.000101 * jc) +
                        std::sin(rad(3 * mean_anom)) * 0.000289;
  const double true_long = mean_long + center;
  const double omega = 125.04 - 1934.136 * jc;
  const double apparent_long = true_long - 0.00569 - 0.00478 * std::sin(rad(omega));
  const double mean_obliquity =
      23.0 + (26.0 + (21.448 - jc * (46.815 + jc * (0.00059 - jc * 0.001813))) / 60.0) / 60.0;
  const double obliquity = mean_obliquity + 0.00256 * std::cos(rad(omega));
  const double declination = deg(std::asin(std::sin(rad(obliquity)) * std::sin(rad(apparent_long))));
  const double y = std::pow(std::tan(rad(obliquity / 2.0)), 2.0);
  const double eot = 4.0 * deg(y * std::sin(2.0 * rad(mean_long)) - 2.0 * ecc * std::sin(rad(mean_anom)) +
                               4.0 * ecc * y * std::sin(rad(mean_anom)) * std::cos(2.0 * rad(mean_long)) -
                               0.5 * y * y * std::sin(4.0 * rad(mean_long)) -
                               1.25 * ecc * ecc * std::sin(2.0 * rad(mean_anom)));
  const double utc_minutes = time.hour * 60.0 + time.minute + time.second / 60.0;
  const double true_solar_minutes = std::fmod(utc_minutes + eot + 4.0 * obs.longitude_deg + 1440.0 * 2, 1440.0);
  const double hour_angle = true_solar_minutes / 4.0 < 0 ? true_solar_minutes / 4.0 + 180.0 : true_solar_minutes / 4.0 - 180.0;

  const double lat = rad(obs.latitude_deg), dec = rad(declination);
  const double cos_zenith =
      std::clamp(std::sin(lat) * std::sin(dec) + std::cos(lat) * std::cos(dec) * std::cos(rad(hour_angle)), -1.0, 1.0);
  const double zenith = deg(std::acos(cos_zenith));
  // Azimuth from the spherical triangle; at the poles or the zenith it is undefined, so pick 180.
  double azimuth = 180.0;
  const double denom = std::cos(lat) * std::sin(rad(zenith));
  if (std::abs(denom) > 1e-12) {
    const double c = std::clamp((std::sin(lat) * cos_zenith - std::sin(dec)) / denom, -1.0, 1.0);
    azimuth = hour_angle > 0 ? wrap360(deg(std::acos(c)) + 180.0) : wrap360(540.0 - deg(std::acos(c)));
  }
  SolarPosition p;
  p.elevation_deg = 90.0 - zenith;
  p.apparent_elevation_deg = p.elevation_deg + refraction_deg(p.elevation_deg, obs.pressure_mbar, obs.temperature_c);
  p.azimuth_deg = azimuth;
  p.declination_deg = declination;
  p.equation_of_time_min = eot;
  return p;
}

glm::vec3 sun_direction(double elevation_deg, double azimuth_deg) {
  const double el = rad(elevation_deg), az = rad(azimuth_deg);
  return glm::vec3(float(std::sin(az) * std::cos(el)), float(std::sin(el)), float(-std::cos(az) * std::cos(el)));
}

glm::vec3 sun_direction_at_local_time(const std::string& date, const std::string& time, double utc_offset_hours,
                                      const Observer& observer) {
  const int offset_min = static_cast<int>(std::lround(utc_offset_hours * 60.0));
  char zone[16];
  std::snprintf(zone, sizeof zone, "%c%02d:%02d", offset_min < 0 ? '-' : '+', std::abs(offset_min) / 60,
                std::abs(offset_min) % 60);
  const SolarPosition p = solar_position(parse_iso8601(date + "T" + time + zone), observer);
  return sun_direction(p.apparent_elevation_deg, p.azimuth_deg);
}

}  // namespace skyglass::sun
