// What the window draws (docs/drive.md): the road as a 3D ribbon from the route geometry
// (elevation and bank included; an imported road's own lane widths) with its lanes, markings or
// ruts, shoulders, verges and roadside posts, told apart by surface and friction; the vehicle
// (body, cab, wheels turning and steering). Geometry is built in doubles relative to a local
// origin, then stored as floats.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/vehicle_model.hpp"
#include "road/road_def.hpp"
#include "road/route_geometry.hpp"
#include "sim/scenario.hpp"
#include "window/gl_util.hpp"

namespace iwdsim::road {
class LanedRoute;
}

namespace iwdsim::window {

/// How the road looks.
struct RoadLook {
  std::string surface = "asphalt";  ///< asphalt | gravel | soil (others drawn as asphalt)
  double lane_width_m = road::kDefaultLaneWidthM;  ///< two lanes, one each way [m]
  double post_spacing_m = 50.0;                    ///< roadside posts on both sides [m]
  double behind_m = 150.0;                         ///< road built behind the vehicle [m]
  double ahead_m = 900.0;                          ///< ... and ahead of it [m]
  double step_m = 2.0;                             ///< ribbon resolution along the road [m]
};

/// The look of the scenario's road: its surface and lane width (from the road file of a
/// generated route), the rest at RoadLook's defaults.
RoadLook road_look(const sim::Scenario& scenario);

/// Base colour of a surface at friction μ, and its wetness share for the sheen.
glm::vec3 surface_colour(const std::string& surface, double mu, float& wet);

class RoadScene {
 public:
  RoadScene(const core::Route& route, RoadLook look);
  RoadScene(core::Route&&, RoadLook) = delete;

  /// Makes sure the mesh covers the road around `s_m`; returns true when it was rebuilt.
  bool update(double s_m);
  const std::vector<Vertex>& vertices() const { return verts_; }
  glm::dvec3 origin() const { return origin_; }  ///< world position of the mesh origin [m]
  /// Centre-line point and the road's height there (world frame).
  road::PlanPoint centre(double s_m) { return geometry_.at(s_m); }
  road::RouteGeometry& geometry() { return geometry_; }
  const RoadLook& look() const { return look_; }
  /// Half the width of the ribbon's driving surface: one lane [m].
  double half_width_m() const { return look_.lane_width_m; }
  /// Height of the road surface at `s_m`, `lateral_m` left of the centre line (the bank tilts
  /// it across the road) [m], world frame.
  double surface_z_m(double s_m, double lateral_m);

  /// The road's cross-section at s: how far the surface reaches left and right of the route's
  /// line [m], where its lane lines are [m, left positive], and the bank's tangent.
  struct CrossSection {
    double left_m = 0.0, right_m = 0.0;
    std::array<double, 2> marks{};
    int n_marks = 0;
    double tan_bank = 0.0;
  };
  /// An imported road (road::LanedRoute) gives its lanes' widths; any other two lanes of
  /// RoadLook::lane_width_m about the centre line.
  CrossSection cross_section(double s_m) const;

 private:
  CrossSection cross_section(double s_m, double bank_rad) const;  // with the road's bank there
  void build(double s_from, double s_to);
  const core::Route& route_;
  RoadLook look_;
  road::RouteGeometry geometry_;
  const road::LanedRoute* laned_ = nullptr;  // the route, when imported from OpenDRIVE
  std::vector<Vertex> verts_;
  glm::dvec3 origin_{0.0};
  double built_from_ = 1.0, built_to_ = 0.0;
};

/// The vehicle as boxes and wheels, in body axes at the centre of mass on the ground (x forward,
/// y left, z up from the ground).
struct VehicleMeshes {
  std::vector<Vertex> body;   ///< chassis, cab, load bed
  std::vector<Vertex> wheel;  ///< one wheel at the origin, axis along y, with a marked rim
};
VehicleMeshes vehicle_meshes(const core::VehicleModel& model);

}  // namespace iwdsim::window
