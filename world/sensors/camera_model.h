#pragma once

#include <optional>

#include <Eigen/Core>

namespace povbench {

// What a scenario says of the camera (docs/formats.md, camera). The
// intrinsics come from hfov_deg unless fx (and optionally fy, cx, cy) are
// given; negative values mean "not given".
struct CameraSpec {
  int width = 640;
  int height = 480;
  double hfov_deg = 69.4;
  double fx = -1.0;
  double fy = -1.0;
  double cx = -1.0;
  double cy = -1.0;
  double pitch_deg = 10.0;  // Down positive.
  double mount_height = 0.5;
  double mount_forward = 0.2;
  double depth_range = 6.0;

  bool operator==(const CameraSpec&) const = default;
};

// A calibrated pinhole fixed on the robot: intrinsics, mounting and the
// ground-plane calibration. Free of Box2D, so planners may use it.
//
// Frames: body B (x forward, y left, z up, origin on the ground under the
// body origin); camera C (x right, y down, z along the optical axis). Image
// coordinates are continuous: pixel (u, v) covers [u, u+1) x [v, v+1) and its
// centre is (u + 0.5, v + 0.5); a point projects to u = fx X/Z + cx.
class CameraModel {
 public:
  CameraModel() : CameraModel(CameraSpec{}) {}
  // Throws std::invalid_argument on impossible geometry; the scenario loader
  // reports it with the file and JSON path first.
  explicit CameraModel(const CameraSpec& spec);

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double pitch() const { return pitch_; }  // Radians, down positive.
  // Radians between the left and right image borders.
  double HorizontalFov() const;
  double mount_height() const { return mount_height_; }
  double mount_forward() const { return mount_forward_; }
  double depth_range() const { return depth_range_; }
  const CameraSpec& spec() const { return spec_; }

  // The camera centre in B.
  Eigen::Vector3d Position() const;
  Eigen::Vector3d CameraToBody(const Eigen::Vector3d& p_camera) const;
  Eigen::Vector3d BodyToCamera(const Eigen::Vector3d& p_body) const;

  // Direction in B of the ray through image point (u, v), scaled so that
  // its component along the optical axis is 1 (so depth = ray parameter).
  Eigen::Vector3d RayInBody(double u, double v) const;

  // Image point of a point in B; nullopt when it is not in front of the
  // camera (optical depth <= 0). The result may lie outside the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_body) const;
  std::optional<Eigen::Vector2d> ProjectGround(
      const Eigen::Vector2d& ground_body) const;

  // The ground point in B seen at image point (u, v); nullopt at or above
  // the ground's vanishing line, where the ray never meets the ground.
  std::optional<Eigen::Vector2d> GroundPoint(double u, double v) const;

  // Point in B at image point (u, v) and optical depth `depth`.
  Eigen::Vector3d BackProject(double u, double v, double depth) const;

  // Row (continuous v) of the ground's vanishing line: rays above it never
  // meet the ground.
  double VanishingRow() const;

  // Distance ahead of the body origin (B x) of the ground seen at the
  // centre of row `row` in the image's middle column; nullopt above the
  // vanishing line.
  std::optional<double> GroundForwardAtRow(int row) const;
  // Row whose centre sees the ground at `forward` metres ahead of the body
  // origin on the centre line (continuous v).
  std::optional<double> RowOfGroundForward(double forward) const;

  // Width in pixels of a ground segment `width_m` wide, centred on the image
  // centre line, at the ground distance seen in row `row`. Rows at or above
  // the vanishing line use the farthest ground row below it.
  double GroundWidthPixelsAtRow(int row, double width_m) const;

 private:
  CameraSpec spec_;
  int width_;
  int height_;
  double fx_, fy_, cx_, cy_;
  double pitch_;
  double mount_height_;
  double mount_forward_;
  double depth_range_;
  Eigen::Matrix3d camera_to_body_;  // Columns: camera axes in B.
};

}  // namespace povbench
