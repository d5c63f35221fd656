#include "world/sensors/camera_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/fixed_text.h"

namespace povbench {

using Eigen::Vector2d;
using Eigen::Vector3d;

CameraModel::CameraModel(const CameraSpec& spec) : spec_(spec) {
  if (spec.width < 2 || spec.height < 2 || spec.width > 8192 ||
      spec.height > 8192) {
    throw std::invalid_argument("width and height must be in [2, 8192]");
  }
  width_ = spec.width;
  height_ = spec.height;
  if (spec.fx > 0.0) {
    fx_ = spec.fx;
  } else {
    if (!(spec.hfov_deg > 0.0 && spec.hfov_deg < 179.0)) {
      throw std::invalid_argument("hfov_deg must be in (0, 179)");
    }
    fx_ = 0.5 * width_ / std::tan(0.5 * spec.hfov_deg * std::numbers::pi / 180);
  }
  fy_ = spec.fy > 0.0 ? spec.fy : fx_;
  cx_ = spec.cx >= 0.0 ? spec.cx : 0.5 * width_;
  cy_ = spec.cy >= 0.0 ? spec.cy : 0.5 * height_;
  pitch_ = spec.pitch_deg * std::numbers::pi / 180.0;
  mount_height_ = spec.mount_height;
  mount_forward_ = spec.mount_forward;
  depth_range_ = spec.depth_range;
  if (!(mount_height_ > 0.0)) {
    throw std::invalid_argument("mount_height must be > 0");
  }
  if (!(depth_range_ > 0.0)) {
    throw std::invalid_argument("depth_range must be > 0");
  }
  const double c = std::cos(pitch_);
  const double s = std::sin(pitch_);
  // Camera axes in B: x right = -y_B; z optical = (cos p, 0, -sin p);
  // y down = z x x.
  camera_to_body_.col(0) = Vector3d(0.0, -1.0, 0.0);
  camera_to_body_.col(1) = Vector3d(-s, 0.0, -c);
  camera_to_body_.col(2) = Vector3d(c, 0.0, -s);
  // Every ray must point forward (positive B x), or the image would see
  // behind the robot and the ground calibration would fold over.
  for (double v : {0.0, static_cast<double>(height_)}) {
    if (RayInBody(0.5 * width_, v).x() <= 1e-6) {
      throw std::invalid_argument(
          "pitch_deg and the vertical field of view make rays point "
          "backwards (pitch_deg=" +
          Rounded(spec.pitch_deg) + ")");
    }
  }
}

Vector3d CameraModel::Position() const {
  return {mount_forward_, 0.0, mount_height_};
}

Vector3d CameraModel::CameraToBody(const Vector3d& p_camera) const {
  return camera_to_body_ * p_camera + Position();
}

Vector3d CameraModel::BodyToCamera(const Vector3d& p_body) const {
  return camera_to_body_.transpose() * (p_body - Position());
}

Vector3d CameraModel::RayInBody(double u, double v) const {
  return camera_to_body_ * Vector3d((u - cx_) / fx_, (v - cy_) / fy_, 1.0);
}

std::optional<Vector2d> CameraModel::Project(const Vector3d& p_body) const {
  const Vector3d p = BodyToCamera(p_body);
  if (p.z() <= 1e-9) {
    return std::nullopt;
  }
  return Vector2d(fx_ * p.x() / p.z() + cx_, fy_ * p.y() / p.z() + cy_);
}

std::optional<Vector2d> CameraModel::ProjectGround(
    const Vector2d& ground_body) const {
  return Project(Vector3d(ground_body.x(), ground_body.y(), 0.0));
}

std::optional<Vector2d> CameraModel::GroundPoint(double u, double v) const {
  const Vector3d ray = RayInBody(u, v);
  if (ray.z() >= -1e-12) {
    return std::nullopt;
  }
  const double t = mount_height_ / -ray.z();
  const Vector3d p = Position() + t * ray;
  return Vector2d(p.x(), p.y());
}

Vector3d CameraModel::BackProject(double u, double v, double depth) const {
  return Position() + depth * RayInBody(u, v);
}

double CameraModel::VanishingRow() const {
  // Rays with zero B z: (v - cy)/fy * (-cos p) - sin p = 0.
  return cy_ - fy_ * std::tan(pitch_);
}

std::optional<double> CameraModel::GroundForwardAtRow(int row) const {
  const auto p = GroundPoint(cx_, row + 0.5);
  if (!p) {
    return std::nullopt;
  }
  return p->x();
}

std::optional<double> CameraModel::RowOfGroundForward(double forward) const {
  const auto pixel = ProjectGround(Vector2d(forward, 0.0));
  if (!pixel) {
    return std::nullopt;
  }
  return pixel->y();
}

double CameraModel::GroundWidthPixelsAtRow(int row, double width_m) const {
  // The farthest row that still sees the ground, for rows above it.
  const int lowest_sky_row = static_cast<int>(std::floor(VanishingRow()));
  const int ground_row = std::max(row, lowest_sky_row + 1);
  const auto ground = GroundPoint(cx_, ground_row + 0.5);
  if (!ground) {
    return 0.0;
  }
  const auto left = ProjectGround(Vector2d(ground->x(), 0.5 * width_m));
  const auto right = ProjectGround(Vector2d(ground->x(), -0.5 * width_m));
  if (!left || !right) {
    return 0.0;
  }
  return std::abs(right->x() - left->x());
}

double CameraModel::HorizontalFov() const {
  return std::atan(cx_ / fx_) + std::atan((width_ - cx_) / fx_);
}

}  // namespace povbench
