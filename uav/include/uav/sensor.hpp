#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include <uav/error.hpp>
#include <uav/geometry.hpp>
#include <uav/obstacle.hpp>

namespace uav {

/// Parameters of the obstacle sensor.
///
/// The footprint is the closed circular sector of radius `range` centred on
/// the UAV, spanning `field_of_view` (the FULL angle) centred on the heading:
/// bearings in [-field_of_view/2, +field_of_view/2]. 2*pi is a full disc.
struct SensorSpec {
  double range = 150.0;                     ///< feet, > 0
  double field_of_view = std::numbers::pi;  ///< full angle, rad, in (0, 2*pi]
  double range_noise_sd = 0.0;              ///< feet, >= 0 (0: no noise on d)
  double bearing_noise_sd = 0.0;            ///< rad, >= 0 (0: no noise on alpha)
  std::uint64_t seed = 1;                   ///< seed of the noise generator
  /// Throws `uav::Error` if invalid; `where` prefixes the messages
  /// (e.g. `/sensor` gives `/sensor/range: ...`).
  void validate(std::string_view where = "sensor") const;
};

/// One obstacle seen by the sensor.
struct Detection {
  std::size_t obstacle = 0;  ///< index into the obstacles passed to `Sensor::sense`
  /// Distance from the UAV to the nearest point of the obstacle's boundary
  /// inside the footprint, feet (noisy if range noise is on; never < 0).
  double d = 0.0;
  /// Bearing of that point relative to the heading, rad, positive to the left
  /// (counter-clockwise), wrapped to (-pi, pi] (noisy if bearing noise is on).
  double alpha = 0.0;
  Vec2 point = Vec2::Zero();  ///< that boundary point, world frame, noise-free
  bool inside = false;        ///< the UAV is inside the obstacle (a collision)
  /// The obstacle's velocity, world frame, ft/s, noise-free (a tracking sensor's estimate;
  /// zero for a static obstacle).
  Vec2 velocity = Vec2::Zero();
  /// The obstacle's silhouette as the sensor sees it: of the boundary points within `range`
  /// (the field of view decides only whether the obstacle is detected at all), the one
  /// furthest counter-clockwise and the one furthest clockwise as seen from the UAV, and
  /// their bearings relative to the heading, unwrapped about `alpha` so that
  /// right_alpha <= alpha <= left_alpha (the span may exceed pi around a concave obstacle).
  /// Noise-free. A circle wholly in range gives its two tangent points.
  Vec2 left_point = Vec2::Zero();
  Vec2 right_point = Vec2::Zero();
  double left_alpha = 0.0;   ///< rad
  double right_alpha = 0.0;  ///< rad
};

/// Range- and field-of-view-limited obstacle detector with optional seeded
/// Gaussian noise. Same seed and same calls give the same readings.
class Sensor {
 public:
  /// Validates `spec` and seeds the generator with `spec.seed`.
  explicit Sensor(const SensorSpec& spec, std::string_view where = "sensor");

  /// The spec it was built from.
  const SensorSpec& spec() const noexcept { return spec_; }

  /// Restarts the noise sequence from `seed`.
  void reseed(std::uint64_t seed) noexcept;

  /// Clears `out` and appends one `Detection` per obstacle whose boundary has
  /// a point inside the footprint of a UAV at `position` with `heading`, in
  /// obstacle order. Allocates only if `out` must grow (reserve
  /// `obstacles.size()` to never allocate). Noise draws, per detection: d then
  /// alpha (each only if its sd is > 0).
  void sense(const Vec2& position, double heading, std::span<const Obstacle> obstacles,
             std::vector<Detection>& out);

 private:
  SensorSpec spec_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace uav
