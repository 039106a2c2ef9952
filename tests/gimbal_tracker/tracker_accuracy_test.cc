// The tracker in a closed loop with the simulator's rig models
// (tracker_sim.h): its position error against ground truth with the UAV
// ~10 m ahead, the track held through a 2 s occlusion, a longer loss going
// lost and the UAV reacquired when it shows again. Printed figures: median
// and p95 position error, the error during and after the occlusion.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "tests/gimbal_tracker/tracker_sim.h"

namespace flisp::tracker::test {
namespace {

std::vector<double> errors_between(const std::vector<SimSample>& samples, double from, double to) {
  std::vector<double> e;
  for (const SimSample& s : samples) {
    if (s.t_s >= from && s.t_s < to && s.estimate.has_estimate) {
      e.push_back((s.estimate.position - s.truth).norm());
    }
  }
  return e;
}

// FLISP_TRACKER_TRACE=n prints the run, every n-th output (50 a second).
void trace(const std::vector<SimSample>& samples) {
  const char* every = std::getenv("FLISP_TRACKER_TRACE");
  if (!every) return;
  const std::size_t step = static_cast<std::size_t>(std::max(1, std::atoi(every)));
  for (std::size_t i = 0; i < samples.size(); i += step) {
    const SimSample& s = samples[i];
    std::printf("%6.2f %-9s image %-9s scan %-9s err %7.3f sigma %6.3f off-axis %6.3f truth %6.2f %6.2f %6.2f est %6.2f %6.2f %6.2f v %5.2f %5.2f %5.2f\n",
                s.t_s, to_string(s.estimate.state), to_string(s.image_result),
                to_string(s.scan_result), (s.estimate.position - s.truth).norm(),
                std::sqrt(s.estimate.position_covariance.trace()), s.off_axis_rad, s.truth.x(),
                s.truth.y(), s.truth.z(), s.estimate.position.x(), s.estimate.position.y(),
                s.estimate.position.z(), s.estimate.velocity.x(), s.estimate.velocity.y(),
                s.estimate.velocity.z());
  }
}

const SimSample* first_in_state(const std::vector<SimSample>& samples, TrackState state,
                                double from) {
  for (const SimSample& s : samples) {
    if (s.t_s >= from && s.estimate.state == state) return &s;
  }
  return nullptr;
}

TEST_CASE("the tracker keeps the UAV within 0.2 m at 10 m (median and p95)", "[gimbal_tracker]") {
  TrackerSim sim;
  SimScenario scenario;
  const std::vector<SimSample> samples = sim.run(scenario);
  trace(samples);
  const SimSample* tracking = first_in_state(samples, TrackState::kTracking, 0.0);
  REQUIRE(tracking != nullptr);
  std::printf("acquired after %.2f s\n", tracking->t_s);
  CHECK(tracking->t_s < 3.0);
  // Settled: from 2 s after acquisition to the end.
  const std::vector<double> e = errors_between(samples, tracking->t_s + 2.0, 1e9);
  REQUIRE(e.size() > 500);
  int tracked = 0, in_view = 0, count = 0;
  double yaw_error = 0.0;
  for (const SimSample& s : samples) {
    if (s.t_s < tracking->t_s + 2.0) continue;
    ++count;
    tracked += s.estimate.state == TrackState::kTracking;
    in_view += s.off_axis_rad < 0.1;
    yaw_error = std::max(yaw_error, std::abs(std::remainder(s.estimate.yaw_rad - s.truth_yaw_rad,
                                                            2.0 * M_PI)));
  }
  const double median = quantile(e, 0.5), p95 = quantile(e, 0.95);
  std::printf("position error at %.0f m: median %.3f m, p95 %.3f m, max %.3f m over %zu samples; "
              "largest yaw error %.3f rad\n",
              scenario.uav_ahead_m, median, p95, quantile(e, 1.0), e.size(), yaw_error);
  CHECK(median < 0.2);
  CHECK(p95 < 0.2);
  CHECK(tracked == count);
  CHECK(in_view == count);  // the head keeps the UAV within 0.1 rad of the camera's axis
  CHECK(yaw_error < 0.3);
}

TEST_CASE("the track coasts through a 2 s occlusion and tracks again after it", "[gimbal_tracker]") {
  TrackerSim sim;
  SimScenario scenario;
  scenario.duration_s = 16.0;
  scenario.visible = [](double t) { return t < 8.0 || t >= 10.0; };
  const std::vector<SimSample> samples = sim.run(scenario);
  trace(samples);
  REQUIRE(first_in_state(samples, TrackState::kTracking, 0.0) != nullptr);
  bool lost = false, coasted = false;
  for (const SimSample& s : samples) {
    if (s.t_s < 8.0) continue;
    lost |= s.estimate.state == TrackState::kLost;
    coasted |= s.estimate.state == TrackState::kCoasting;
  }
  CHECK_FALSE(lost);
  CHECK(coasted);
  const SimSample* back = first_in_state(samples, TrackState::kTracking, 10.0);
  REQUIRE(back != nullptr);
  const std::vector<double> during = errors_between(samples, 8.0, 10.0);
  const std::vector<double> after = errors_between(samples, back->t_s + 1.0, 1e9);
  std::printf("occlusion 8-10 s: largest error while coasting %.3f m; tracking again at %.2f s; "
              "then median %.3f m, p95 %.3f m\n",
              quantile(during, 1.0), back->t_s, quantile(after, 0.5), quantile(after, 0.95));
  CHECK(back->t_s < 10.5);
  CHECK(quantile(during, 1.0) < 1.0);
  CHECK(quantile(after, 0.95) < 0.2);
}

TEST_CASE("a long loss goes lost and the UAV is reacquired when it shows again", "[gimbal_tracker]") {
  TrackerSim sim;
  SimScenario scenario;
  scenario.duration_s = 20.0;
  scenario.visible = [](double t) { return t < 5.0 || t >= 11.0; };
  const std::vector<SimSample> samples = sim.run(scenario);
  trace(samples);
  REQUIRE(first_in_state(samples, TrackState::kTracking, 0.0) != nullptr);
  const SimSample* lost = first_in_state(samples, TrackState::kLost, 5.0);
  REQUIRE(lost != nullptr);
  std::printf("hidden from 5 s: lost at %.2f s (%s)\n", lost->t_s, lost->estimate.reason.c_str());
  CHECK(lost->t_s > 7.9);  // coasted for the coasting limit first
  CHECK(lost->t_s < 8.2);
  CHECK_FALSE(lost->estimate.has_estimate);
  CHECK_THAT(lost->estimate.reason, Catch::Contains("fix for 3"));
  const SimSample* back = first_in_state(samples, TrackState::kTracking, 11.0);
  REQUIRE(back != nullptr);
  const std::vector<double> after = errors_between(samples, back->t_s + 2.0, 1e9);
  std::printf("visible again from 11 s: reacquired at %.2f s; then median %.3f m, p95 %.3f m\n",
              back->t_s, quantile(after, 0.5), quantile(after, 0.95));
  CHECK(back->t_s < 15.0);
  CHECK(quantile(after, 0.95) < 0.2);
}

TEST_CASE("per-frame processing time of the tracker", "[.benchmark][gimbal_tracker]") {
  TrackerSim sim;
  SimScenario scenario;
  scenario.duration_s = 10.0;
  sim.run(scenario);
  std::printf("tracker per image: median %.2f ms, p95 %.2f ms; per scan: median %.2f ms, p95 %.2f ms\n",
              1e3 * quantile(sim.image_seconds(), 0.5), 1e3 * quantile(sim.image_seconds(), 0.95),
              1e3 * quantile(sim.scan_seconds(), 0.5), 1e3 * quantile(sim.scan_seconds(), 0.95));
  CHECK(sim.image_seconds().size() == 300);
}

}  // namespace
}  // namespace flisp::tracker::test
