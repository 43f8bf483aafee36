// Route export (docs/model.md §6.3, docs/routes.md §4): route CSV with geometry columns, and
// OpenDRIVE (.xodr) plan view (line/arc/spiral records fitted to k(s)), elevation profile and
// lane material friction.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "road/road_def.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::io {

/// Longest route the writers accept [m] (10 000 km): the geometry is integrated on 1 m nodes
/// whatever the row spacing (docs/model.md §6), about a second of CPU per 1000 km.
inline constexpr double kMaxRouteLength_m = 1e7;
/// Most rows write_route_csv writes (length_m / spacing_m + 2).
inline constexpr double kMaxRouteRows = 1e7;

/// A value of the route that is not a finite number (NaN, ±∞): the writer stops, removes what
/// it wrote, and the command reports a numerical failure (exit status 3, docs/interface.md).
class NonFiniteRouteValue : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether the route has a bank angle anywhere (a tabulated route, e.g. an OpenDRIVE import,
/// with a nonzero RoadPoint::bank_rad): route files then carry a `bank_rad` column.
bool route_has_bank(const core::Route& route);

/// Writes rows s = 0, spacing, 2·spacing, … and s = length_m with the columns
/// `s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad`, and `bank_rad` [rad] when
/// route_has_bank (docs/model.md §6.3). Written to
/// a private temporary name and renamed, so no half-written file is left. `length_m` in (0,
/// kMaxRouteLength_m], `spacing_m` > 0 [m] with at most kMaxRouteRows rows (std::invalid_argument
/// otherwise). Streams in constant memory: `geometry` forgets the nodes it has written
/// (forget_before), so pass a fresh one or one not needed again before length_m. Throws
/// std::runtime_error on an I/O failure, NonFiniteRouteValue on a value that is not finite.
void write_route_csv(const std::filesystem::path& file, const core::Route& route,
                     road::RouteGeometry& geometry, double length_m, double spacing_m);

/// How closely the OpenDRIVE plan view follows the route's centre line.
struct XodrFit {
  int records = 0;  ///< planView geometry records written
  /// Enforced bound [m]: every record is chosen so that max|Δk|·ℓ²/2 <= tolerance_m (Δk the
  /// deviation of the route's k(s) at the 1 m nodes from the record's linear curvature, ℓ its
  /// length) and then shortened until its distance from RouteGeometry, sampled every 0.25 m,
  /// is <= tolerance_m.
  double tolerance_m = 0.0;
  /// Largest distance [m] between the records' centre line and RouteGeometry, measured every
  /// 0.25 m along every record as read back from the document (also written into the file as
  /// userData).
  double max_position_error_m = 0.0;
};

/// The driving lanes of an exported road, one each side; from the road definition (its file's
/// `surface` and `lane_width_m`).
struct XodrLanes {
  std::string surface = "asphalt";                 ///< material label of both lanes
  double lane_width_m = road::kDefaultLaneWidthM;  ///< width of each lane [m], > 0
};

/// Writes an OpenDRIVE 1.6 file with one road of `length_m` [m]: plan view as line / arc / spiral
/// records (each starting exactly on the integrated centre line, so errors do not accumulate),
/// elevation as cubic records every 5 m (Hermite in z and dz/ds), and one driving lane each side
/// (`lanes.lane_width_m` wide) whose material friction is μ(s) every 10 m, with the road's
/// surface label. Written to a private temporary name and renamed. Throws std::runtime_error on
/// an I/O failure, std::invalid_argument for a length outside (0, kMaxRouteLength_m].
XodrFit write_route_xodr(const std::filesystem::path& file, const core::Route& route,
                         road::RouteGeometry& geometry, double length_m,
                         const XodrLanes& lanes = {}, double tolerance_m = 0.02);

/// A road read back from an OpenDRIVE file (only what write_route_xodr writes).
struct XodrRoad {
  struct Geometry {
    double s_m, x_m, y_m, hdg_rad, length_m, curv_start_per_m, curv_end_per_m;
  };
  struct Elevation {
    double s_m, a, b, c, d;
  };
  struct Material {
    double s_m, friction;
    std::string surface;
  };
  double length_m = 0.0;
  std::vector<Geometry> plan;
  std::vector<Elevation> elevation;
  std::vector<Material> materials;  ///< of lane −1 (right), s from the road start
  double lane_width_m = 0.0;        ///< constant width of lane −1 (right) [m]; 0 if none
  /// Centre-line point at `s_m`: heading is exact (quadratic in s on a spiral), position by
  /// 8-point Gauss–Legendre quadrature per 2 m (error < 1e-9 m).
  road::PlanPoint at(double s_m) const;
  /// Friction of the material record in force at `s_m`.
  double friction_at(double s_m) const;
};

/// Reads an OpenDRIVE file written by write_route_xodr; throws std::runtime_error if the file is
/// missing or not OpenDRIVE.
XodrRoad read_route_xodr(const std::filesystem::path& file);

}  // namespace iwdsim::io
