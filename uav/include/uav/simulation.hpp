#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <uav/arbiter.hpp>
#include <uav/avoidance.hpp>
#include <uav/avoider.hpp>
#include <uav/dynamics.hpp>
#include <uav/obstacle.hpp>
#include <uav/path.hpp>
#include <uav/potential_field.hpp>
#include <uav/scenario.hpp>
#include <uav/sensor.hpp>
#include <uav/tracker.hpp>
#include <uav/velocity_obstacle.hpp>

namespace uav {

/// One logged instant.
struct Sample {
  double t = 0.0;                ///< s
  Vec2 position = Vec2::Zero();  ///< ft
  double course = 0.0;           ///< direction of motion (course()), rad in (-pi, pi]
  double speed = 0.0;            ///< |X'|, ft/s
  Mode mode = Mode::track;
  double cross_track = 0.0;    ///< signed distance to the path, ft, + left of travel
  double nearest = 0.0;        ///< smallest signed distance to any obstacle, ft (inf if none)
  std::size_t detections = 0;  ///< obstacles the sensor reported
  /// Avoid mode: the rules' inputs d (ft) and alpha (rad) for the dominant reading
  /// (AvoidanceDecision::rule_d, rule_alpha); NaN in the other modes, when nothing was in view,
  /// for a policy without rules and at the run's last sample (no command follows it).
  double rule_d = std::numeric_limits<double>::quiet_NaN();
  double rule_alpha = std::numeric_limits<double>::quiet_NaN();
  /// Avoid mode: the change of course the avoider commanded at this sample, rad, + left (0
  /// while it holds the course with nothing in view); NaN in track and rejoin and at the last
  /// sample.
  double heading_change = std::numeric_limits<double>::quiet_NaN();
};

/// The pose of an obstacle at a sample.
struct ObstaclePose {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
};

/// One stretch of avoid mode and the rejoin that follows it.
struct Episode {
  double start = 0.0;              ///< s, avoider takes control
  double end = 0.0;                ///< s, control handed back (or end of run)
  std::optional<double> rejoined;  ///< s, |cross-track| <= tolerance again
};

/// The numbers a run is judged by (docs/uav.md, "Metrics").
struct Metrics {
  bool collision = false;          ///< the UAV was inside an obstacle at some sample
  double min_clearance = 0.0;      ///< min over samples and obstacles of the signed distance, ft
  double cross_track_rms = 0.0;    ///< ft, over all samples
  double cross_track_max = 0.0;    ///< ft, max |cross-track|
  double path_length_ratio = 0.0;  ///< distance flown / path length
  std::optional<double> time_to_rejoin;  ///< s, longest end-of-avoidance-to-rejoined time
  /// Every avoidance was followed by a rejoin; an avoidance the run ended in by arriving
  /// (still rejoining when it reached the end) counts as not applicable, not as failed.
  bool rejoined = true;
  /// s, the first sample whose control point (the tracker's look-ahead point for the unicycle,
  /// the UAV itself for the paper model) is within arrival_radius of the path's end, near the
  /// end along the path too. The control point is what the tracker drives onto the end, so
  /// arrival is reachable whatever the look-ahead distance.
  std::optional<double> arrival_time;
  double time_avoiding = 0.0;     ///< s in avoid mode
  std::size_t mode_switches = 0;  ///< changes of mode (chattering shows here)
  std::size_t avoidances = 0;     ///< episodes
  double duration = 0.0;          ///< s simulated
};

/// A finished run.
struct Result {
  std::string name;
  std::vector<Sample> samples;
  std::vector<std::vector<ObstaclePose>> obstacle_poses;  ///< [obstacle][sample]
  std::vector<Episode> episodes;
  Metrics metrics;
};

/// The avoidance policy a spec describes (the fuzzy one loads spec.rulebase).
[[nodiscard]] std::unique_ptr<AvoidancePolicy> make_policy(const ScenarioSpec& spec);

/// Runs a scenario. Deterministic: the same spec (and seed) gives the same result, bit for bit.
///
/// Per step of length `step`: sense (sensor heading = course()), arbitrate, command (avoider or
/// tracker; both saturated by the tracker's limits), log, then advance the UAV (RK4) and the
/// obstacles. The run stops at `duration` or at the first sample that arrives (within
/// arrival_radius of the path's end, near the end along the path too).
class Simulation {
 public:
  /// Validates the spec and builds its avoider_kind's policy (the fuzzy one loads
  /// spec.rulebase); uav::Error / fuzzy::Error.
  explicit Simulation(ScenarioSpec spec);
  /// The same with an avoider built elsewhere: spec.rulebase is ignored and spec.avoider is
  /// replaced by avoider.params(), which then govern the hand-over as well.
  Simulation(ScenarioSpec spec, Avoider avoider);
  /// The same with any avoidance policy (a copy is taken with clone()); spec.avoider governs
  /// the hand-over, spec.rulebase is ignored.
  Simulation(ScenarioSpec spec, const AvoidancePolicy& policy);

  /// Runs from the initial state to the end; each call starts afresh.
  [[nodiscard]] Result run();

  [[nodiscard]] const ScenarioSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const Path& path() const noexcept { return path_; }
  /// The avoidance policy the run uses.
  [[nodiscard]] const AvoidancePolicy& policy() const noexcept { return *policy_; }

 private:
  /// The tracker's command `u`, unless it would turn the UAV toward an obstacle point nearer
  /// than engage_distance: then the nearest course keeping every such point abeam or behind,
  /// at the path's speed (docs/uav.md, "Arbitration"). `cones` is the run's scratch for the
  /// detections' collision cones (computed once per call, reserved by run(): no allocation).
  [[nodiscard]] Command guard(const State& s, const Command& u,
                              std::span<const Detection> detections,
                              std::vector<CollisionCone>& cones) const;

  /// Tag of the constructor that takes a spec which has passed ScenarioSpec::validate.
  struct Validated {};
  /// The one every public constructor ends in: `spec` validated, `policy` the run's policy
  /// (nullptr: make_policy(spec)).
  Simulation(Validated tag, ScenarioSpec spec, std::unique_ptr<AvoidancePolicy> policy);

  ScenarioSpec spec_;
  Path path_;
  Tracker tracker_;
  std::unique_ptr<AvoidancePolicy> policy_;
  std::vector<Obstacle> obstacles_;  ///< at their initial poses; run() flies copies
  Sensor sensor_;                    ///< seeded with spec.seed; run() senses with a copy
};

/// Whether a run passes `uav-sim --check`: no collision, the clearance kept (at least the
/// safety radius), arrived, and rejoined after every avoidance that did not end in arrival.
[[nodiscard]] bool passed(const ScenarioSpec& spec, const Metrics& metrics) noexcept;

/// The metrics of `samples` (and the episodes) for a scenario; used by run() and by tests.
[[nodiscard]] Metrics compute_metrics(const ScenarioSpec& spec, const Path& path,
                                      const std::vector<Sample>& samples,
                                      const std::vector<Episode>& episodes);

}  // namespace uav
