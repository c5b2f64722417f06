// Plans and runs as CSV tables for spreadsheets and flight tools: one row per viewpoint or per
// trajectory sample, local metres and radians, optionally with WGS-84 positions.
#pragma once

#include <optional>
#include <string>

#include "geometry/types.h"
#include "world/plan.h"

namespace asip {

/// A geodetic origin for the local frame (x east, y north, z up, metres).
struct GeoOrigin {
  double lat_deg = 0.0;  ///< WGS-84 latitude, degrees
  double lon_deg = 0.0;  ///< WGS-84 longitude, degrees
  double alt_m = 0.0;    ///< height of the local origin above the ellipsoid (AMSL in QGC), m
};

/// Plan: header "id,x,y,z,yaw" (m, rad), one row per viewpoint in visiting order. With an
/// origin, columns "lat,lon,alt_rel,heading_deg" follow (heading clockwise from north).
std::string PlanToCsv(const Plan& plan, const std::optional<GeoOrigin>& origin = std::nullopt);

/// Run: header "t,x,y,z,yaw" (s, m, rad), one row per trajectory sample; same geo columns.
std::string RunToCsv(const Run& run, const std::optional<GeoOrigin>& origin = std::nullopt);

/// Compass heading (degrees clockwise from north, [0, 360)) of a yaw (rad from +x = east
/// toward +y = north): 90 - yaw_deg, wrapped.
double YawToHeadingDeg(double yaw);

/// Parses "LAT,LON,ALT" (degrees, degrees, metres); throws InputError "NAME: what is wrong".
GeoOrigin ParseGeoOrigin(const std::string& text, const std::string& name = "origin");

}  // namespace asip
