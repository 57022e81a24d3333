#include <uav/avoider.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include <fuzzy/error.hpp>
#include <fuzzy/json.hpp>

namespace uav {
namespace {

/// Outputs an avoider's rulebase may have (v, dtheta and any others, evaluated and dropped).
constexpr std::size_t k_max_outputs = 16;

std::string field(std::string_view where, std::string_view name) {
  std::string s(where);
  s += '/';
  s += name;
  return s;
}

[[noreturn]] void fail(std::string_view where, std::string_view name, std::string_view what,
                       double value) {
  std::ostringstream os;
  os << field(where, name) << ": " << what << ", got " << value;
  throw Error(os.str());
}

std::size_t require(std::optional<std::size_t> index, std::string_view kind,
                    std::string_view name) {
  if (!index) {
    throw Error("avoider: the rulebase has no " + std::string(kind) + " variable '" +
                std::string(name) + "' (it needs inputs d, alpha and outputs v, dtheta)");
  }
  return *index;
}

}  // namespace

void AvoiderParams::validate(std::string_view where) const {
  if (!std::isfinite(engage_distance) || engage_distance <= 0.0) {
    fail(where, "engage_distance", "must be finite and > 0", engage_distance);
  }
  if (!std::isfinite(release_distance) || release_distance < engage_distance) {
    fail(where, "release_distance", "must be finite and >= engage_distance", release_distance);
  }
  if (!std::isfinite(release_time) || release_time < 0.0) {
    fail(where, "release_time", "must be finite and >= 0", release_time);
  }
  if (!(head_on_band >= 0.0 && head_on_band <= std::numbers::pi / 4.0)) {
    fail(where, "head_on_band", "must be in [0, pi/4]", head_on_band);
  }
  if (!std::isfinite(weight_floor) || weight_floor <= 0.0) {
    fail(where, "weight_floor", "must be finite and > 0", weight_floor);
  }
  if (!std::isfinite(escape_speed) || escape_speed < 0.0) {
    fail(where, "escape_speed", "must be finite and >= 0", escape_speed);
  }
}

Avoider::Avoider(std::shared_ptr<const fuzzy::Engine> engine, const AvoiderParams& params)
    : engine_(std::move(engine)), params_(params) {
  if (!engine_) throw Error("avoider: no engine");
  params_.validate();
  d_ = require(engine_->input_index("d"), "input", "d");
  alpha_ = require(engine_->input_index("alpha"), "input", "alpha");
  v_ = require(engine_->output_index("v"), "output", "v");
  dtheta_ = require(engine_->output_index("dtheta"), "output", "dtheta");
  if (engine_->output_count() > k_max_outputs) {
    throw Error("avoider: the rulebase has " + std::to_string(engine_->output_count()) +
                " outputs; at most " + std::to_string(k_max_outputs) + " are supported");
  }
  if (engine_->input_count() != 2) {
    throw Error("avoider: the rulebase must have exactly the inputs d and alpha, it has " +
                std::to_string(engine_->input_count()));
  }
}

Avoider Avoider::load(const std::filesystem::path& rulebase, const AvoiderParams& params) {
  return Avoider(std::make_shared<const fuzzy::Engine>(fuzzy::load_json(rulebase)), params);
}

AvoidanceDecision Avoider::command(double d, double alpha) const noexcept {
  std::array<double, 2> in{};
  in[d_] = d;
  in[alpha_] = wrap_angle(alpha);
  // Outputs beyond v and dtheta are computed and dropped (at most k_max_outputs, checked by
  // the constructor), on the stack: no allocation.
  std::array<double, k_max_outputs> out{};
  AvoidanceDecision r;
  engine_->evaluate(in, std::span<double>(out.data(), engine_->output_count()));
  r.speed = out[v_];
  r.heading_change = out[dtheta_];
  r.valid = std::isfinite(r.speed) && std::isfinite(r.heading_change);
  return r;
}

double Avoider::relative_bearing(const Detection& detection, const Vec2& own_velocity,
                                 double heading) noexcept {
  if (detection.velocity.x() == 0.0 && detection.velocity.y() == 0.0) return detection.alpha;
  // The line of sight is at heading + alpha (the sensor measures from `heading`); measured
  // from the relative velocity w instead, the bearing is heading + alpha - atan2(w).
  const Vec2 w = own_velocity - detection.velocity;
  if (w.squaredNorm() == 0.0) return detection.alpha;
  return wrap_angle(heading + detection.alpha - std::atan2(w.y(), w.x()));
}

bool Avoider::closing(const Detection& detection, double heading) noexcept {
  if (detection.velocity.x() == 0.0 && detection.velocity.y() == 0.0) return false;
  const double los = heading + detection.alpha;
  return detection.velocity.x() * std::cos(los) + detection.velocity.y() * std::sin(los) < 0.0;
}

AvoidanceDecision Avoider::decide(std::span<const Detection> detections, const Vec2& own_velocity,
                                  double heading) {
  AvoidanceDecision best;
  if (detections.empty()) return best;
  double speed = std::numeric_limits<double>::infinity();
  double weighted = 0.0;
  double total = 0.0;
  double heaviest = -1.0;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& det = detections[i];
    if (det.obstacle >= side_.size()) side_.resize(det.obstacle + 1, 0);
    signed char& side = side_[det.obstacle];
    double alpha = relative_bearing(det, own_velocity, heading);
    if (std::abs(alpha) <= params_.head_on_band) {
      // Near the nose: keep the side chosen before; exactly ahead counts as left.
      if (side == 0) side = alpha < 0.0 ? -1 : 1;
      const double magnitude = std::max(std::abs(alpha), 1e-9);
      alpha = side > 0 ? magnitude : -magnitude;
    } else {
      side = alpha < 0.0 ? -1 : 1;
    }
    const AvoidanceDecision one = command(det.d, alpha);
    if (!one.valid) continue;
    const double w = 1.0 / std::pow(std::max(det.d, params_.weight_floor), 2);
    speed = std::min(speed,
                     closing(det, heading) ? std::max(one.speed, params_.escape_speed) : one.speed);
    weighted += w * one.heading_change;
    total += w;
    if (w > heaviest) {
      heaviest = w;
      best.dominant = i;
    }
  }
  if (total <= 0.0) return AvoidanceDecision{};
  best.speed = speed;
  best.heading_change = weighted / total;
  best.valid = true;
  return best;
}

void Avoider::reset() noexcept {
  std::fill(side_.begin(), side_.end(), static_cast<signed char>(0));
}

}  // namespace uav
