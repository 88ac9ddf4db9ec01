// Sinusoidal head scan; tilt runs at twice the pan frequency so the gaze sweeps a figure-eight.
#include "turf/agents/head_control.hpp"

#include <cmath>
#include <numbers>

namespace turf::agents {

HeadTarget HeadControl::update(double time_s) const {
  const double w = 2.0 * std::numbers::pi / params_.period_s;
  return {params_.pan_rad + params_.pan_amplitude_rad * std::sin(w * time_s),
          params_.tilt_rad + params_.tilt_amplitude_rad * std::sin(2.0 * w * time_s)};
}

}  // namespace turf::agents
