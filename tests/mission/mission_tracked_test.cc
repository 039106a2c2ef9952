// The closed loop as on the real team (config/missions/tunnel_tracked.yaml):
// the UAV's position from the gimbal tracker on the simulated camera and
// short-range LiDAR, its setpoints through the MAVLink bridge to the simulated
// PX4 over UDP. On the straight world (100 m): the team reaches the end with
// no collision, the UAV follows inside its communication sphere, and the
// tracker's error against ground truth is printed and bounded. With the camera
// blinded mid-run: the bridge holds within 0.5 s of the track leaving
// TRACKING and says why, nothing collides, and the track comes back after the
// blind window. The test watches the mission's topics itself (ground truths,
// the tracker's estimate and track, the bridge's status). DDS domains 74 and
// 75, MAVLink ports 24574 and 24575.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/clock.h"
#include "core/runtime/dds_domain.h"
#include "core/type_info.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/uav_bridge.h"
#include "flisp/msg/uav_track.h"
#include "tests/mission/mission_run.h"
#include "tests/support/loopback_transport.h"

namespace {

using flisp::core::JsonNode;
using flisp::core::TimeNs;
namespace rt = flisp::core::runtime;

// The sphere of eq. 25 as the monitor and the bridge have it: 3.5 m above the
// UGV's base_link, radius 2.5 m.
constexpr double kSphereHeightM = 3.5;
constexpr double kSphereRadiusM = 2.5;
// The UAV launches 3.5 m ahead of the UGV at 3 m, 1 m outside the sphere, for
// the gimbal to see it (straight above the UGV it cannot): the approach until
// it is inside (by kEnteredMarginM, past the surface it crosses on the way) is
// not counted against it, but it must be over this soon. From then on it may
// not leave the sphere at all.
constexpr double kMaxTimeToEnterS = 6.0;
constexpr double kEnteredMarginM = 0.2;

Eigen::Isometry3d isometry_of(const flisp::msg::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  t.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  return t;
}

double seconds(TimeNs t) { return flisp::core::ns_to_seconds(t); }

template <class T>
TimeNs stamp(const T& m) {
  return flisp::core::from_msg_time(m.header().stamp());
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

struct TrackSample {
  TimeNs t;
  flisp::msg::TrackState state;
};
struct StatusSample {
  TimeNs t;
  bool hold;
  std::string cause;
  std::string reason;
};

// What the test sees of the running mission, from its own DDS participant
// (not one of the lock-step processes: it never holds the clock up).
class MissionObserver {
 public:
  explicit MissionObserver(int domain)
      : dds_(static_cast<uint32_t>(domain), flisp::test::loopback_transport(), "tracked-test/observer",
             "process=tracked-test") {
    using flisp::msg::Odometry;
    using flisp::core::Durability;
    using flisp::core::Reliability;
    using flisp::core::WhenBusy;
    const flisp::core::QoS qos{Reliability::kReliable, Durability::kVolatile, 64, WhenBusy::kQueue};
    const auto& odometry = flisp::core::type_info<Odometry>();
    readers_.push_back(dds_.create_reader("sim/ugv/ground_truth", odometry, qos, [this](const flisp::core::ErasedMessage& m) {
      const auto o = std::static_pointer_cast<const Odometry>(m);
      std::lock_guard<std::mutex> lock(mutex_);
      ugv_truth_[stamp(*o)] = isometry_of(o->pose());
    }));
    readers_.push_back(dds_.create_reader("sim/uav/ground_truth", odometry, qos, [this](const flisp::core::ErasedMessage& m) {
      const auto o = std::static_pointer_cast<const Odometry>(m);
      std::lock_guard<std::mutex> lock(mutex_);
      uav_truth_[stamp(*o)] = isometry_of(o->pose());
    }));
    readers_.push_back(dds_.create_reader("uav/relative_pose", odometry, qos, [this](const flisp::core::ErasedMessage& m) {
      const auto o = std::static_pointer_cast<const Odometry>(m);
      const auto& p = o->pose().position();
      std::lock_guard<std::mutex> lock(mutex_);
      estimates_[stamp(*o)] = Eigen::Vector3d(p.x(), p.y(), p.z());
    }));
    readers_.push_back(dds_.create_reader("uav/track", flisp::core::type_info<flisp::msg::UavTrack>(), qos,
                                          [this](const flisp::core::ErasedMessage& m) {
      const auto k = std::static_pointer_cast<const flisp::msg::UavTrack>(m);
      std::lock_guard<std::mutex> lock(mutex_);
      tracks_.push_back({stamp(*k), k->state()});
    }));
    readers_.push_back(dds_.create_reader("uav/bridge_status", flisp::core::type_info<flisp::msg::BridgeStatus>(), qos,
                                          [this](const flisp::core::ErasedMessage& m) {
      const auto s = std::static_pointer_cast<const flisp::msg::BridgeStatus>(m);
      std::lock_guard<std::mutex> lock(mutex_);
      statuses_.push_back({stamp(*s), s->hold(), s->hold_cause(), s->reason()});
    }));
  }

  // The tracker's position error against ground truth (the UAV relative to
  // the UGV's base_link), one per estimate with both truths of its stamp.
  std::vector<double> estimate_errors() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<double> errors;
    for (const auto& [t, estimate] : estimates_) {
      const auto ugv = ugv_truth_.find(t);
      const auto uav = uav_truth_.find(t);
      if (ugv == ugv_truth_.end() || uav == uav_truth_.end()) continue;
      errors.push_back((ugv->second.inverse() * uav->second.translation() - estimate).norm());
    }
    return errors;
  }

  struct SphereFigures {
    std::optional<double> entered_s;  ///< first time inside
    double outside_after_entry_s = 0;  ///< outside time after that
    double max_distance_after_entry_m = 0;
  };
  SphereFigures sphere() const {
    std::lock_guard<std::mutex> lock(mutex_);
    SphereFigures f;
    std::optional<TimeNs> previous;
    for (const auto& [t, uav] : uav_truth_) {
      const auto ugv = ugv_truth_.find(t);
      if (ugv == ugv_truth_.end()) continue;
      const Eigen::Vector3d centre = ugv->second.translation() + Eigen::Vector3d(0, 0, kSphereHeightM);
      const double d = (uav.translation() - centre).norm();
      if (!f.entered_s && d <= kSphereRadiusM - kEnteredMarginM) f.entered_s = seconds(t);
      if (f.entered_s) {
        f.max_distance_after_entry_m = std::max(f.max_distance_after_entry_m, d);
        if (d > kSphereRadiusM && previous) f.outside_after_entry_s += seconds(t - *previous);
      }
      previous = t;
    }
    return f;
  }

  std::vector<TrackSample> tracks() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<TrackSample> v = tracks_;
    std::sort(v.begin(), v.end(), [](const TrackSample& a, const TrackSample& b) { return a.t < b.t; });
    return v;
  }
  std::vector<StatusSample> statuses() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<StatusSample> v = statuses_;
    std::sort(v.begin(), v.end(), [](const StatusSample& a, const StatusSample& b) { return a.t < b.t; });
    return v;
  }

 private:
  rt::DdsDomain dds_;
  mutable std::mutex mutex_;
  std::map<TimeNs, Eigen::Isometry3d> ugv_truth_, uav_truth_;
  std::map<TimeNs, Eigen::Vector3d> estimates_;
  std::vector<TrackSample> tracks_;
  std::vector<StatusSample> statuses_;
  std::vector<std::unique_ptr<rt::DdsReader>> readers_;
};

flisp::test::MissionRun run_tracked(int domain, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"--mavlink_port", std::to_string(24500 + domain)};
  args.insert(args.end(), extra.begin(), extra.end());
  return flisp::test::run_mission("run", "tunnel_tracked.yaml", "straight", domain, args);
}

void check_reached_end_safely(const flisp::test::MissionRun& run) {
  INFO(run.output.substr(run.output.size() > 6000 ? run.output.size() - 6000 : 0));
  REQUIRE(run.exit_status == 0);
  REQUIRE(run.summary.kind == JsonNode::Kind::kObject);
  const JsonNode& s = run.summary;
  CHECK(s.at("collisions.count").number == 0);
  CHECK(s.at("distance.covered_m").number >= 100.0);
  // The UAV went along with the UGV: it was not left holding somewhere.
  const double ugv_m = s.at("path_quality.driven_tracks.ugv.length_m").number;
  const double uav_m = s.at("path_quality.driven_tracks.uav.length_m").number;
  CHECK(uav_m > 0.9 * ugv_m);
}

void print_tracker_error(const MissionObserver& observer, const std::string& what) {
  const std::vector<double> errors = observer.estimate_errors();
  std::cout << what << ": tracker position error against ground truth over " << errors.size()
            << " estimates: median " << percentile(errors, 0.5) << " m, p95 " << percentile(errors, 0.95)
            << " m, max " << percentile(errors, 1.0) << " m\n";
}

}  // namespace

TEST_CASE("tracked mission: gimbal tracker and MAVLink instead of ground truth", "[tracked]") {
  constexpr int kDomain = 74;
  MissionObserver observer(kDomain);
  const flisp::test::MissionRun run = run_tracked(kDomain);
  check_reached_end_safely(run);

  print_tracker_error(observer, "tracked mission");
  const std::vector<double> errors = observer.estimate_errors();
  REQUIRE(errors.size() > 1000);  // 50 Hz over 100 s, less what the test missed
  CHECK(percentile(errors, 0.5) < 0.2);  // the target at 10 m; here 4-5 m away

  const MissionObserver::SphereFigures sphere = observer.sphere();
  std::cout << "tracked mission: UAV inside the sphere from " << sphere.entered_s.value_or(-1)
            << " s; after that outside " << sphere.outside_after_entry_s << " s, at most "
            << sphere.max_distance_after_entry_m << " m from its centre\n";
  REQUIRE(sphere.entered_s);
  CHECK(*sphere.entered_s < kMaxTimeToEnterS);
  CHECK(sphere.outside_after_entry_s == 0.0);
}

TEST_CASE("tracked mission: the camera blinded, the bridge holds the UAV", "[tracked_blind]") {
  constexpr int kDomain = 75;
  // Blinded from 40 s (of the first image) for 3.5 s: the tracker goes on on
  // the LiDAR alone for its 3 s coasting limit, then loses the track; the
  // camera sees again 0.5 s later, while the UAV (held) is still ahead of the
  // UGV where the gimbal can find it again.
  constexpr double kBlindAfterS = 40.0;
  constexpr double kBlindForS = 3.5;
  MissionObserver observer(kDomain);
  const flisp::test::MissionRun run =
      run_tracked(kDomain, {"--blind_after", std::to_string(kBlindAfterS), "--blind_for", std::to_string(kBlindForS)});
  check_reached_end_safely(run);
  print_tracker_error(observer, "blinded mission");

  const std::vector<TrackSample> tracks = observer.tracks();
  const std::vector<StatusSample> statuses = observer.statuses();
  REQUIRE(!tracks.empty());
  REQUIRE(!statuses.empty());
  // The track leaves TRACKING during the blind window (not before it).
  std::optional<TimeNs> left;
  for (const TrackSample& k : tracks) {
    if (seconds(k.t) >= kBlindAfterS && k.state != flisp::msg::TRACK_TRACKING) {
      left = k.t;
      break;
    }
  }
  REQUIRE(left);
  std::cout << "blinded mission: track left TRACKING at " << seconds(*left) << " s (blinded at "
            << kBlindAfterS << " s)\n";
  CHECK(seconds(*left) < kBlindAfterS + kBlindForS);
  // Without the camera the LiDAR alone is not enough for long: lost in the window.
  const bool lost = std::any_of(tracks.begin(), tracks.end(), [&](const TrackSample& k) {
    return k.t >= *left && seconds(k.t) <= kBlindAfterS + kBlindForS && k.state == flisp::msg::TRACK_LOST;
  });
  CHECK(lost);

  // The bridge holds for the track within 0.5 s, and says so.
  std::optional<StatusSample> hold;
  for (const StatusSample& s : statuses) {
    if (s.t >= *left && s.hold) {
      hold = s;
      break;
    }
  }
  REQUIRE(hold);
  INFO("bridge hold at " << seconds(hold->t) << " s: " << hold->cause << ": " << hold->reason);
  std::cout << "blinded mission: bridge held " << seconds(hold->t - *left) << " s after, " << hold->cause
            << ": " << hold->reason << "\n";
  CHECK(seconds(hold->t - *left) <= 0.5);
  CHECK(hold->cause == "TRACK");
  CHECK(hold->reason.find("track") != std::string::npos);

  // After the blind window the track and the setpoints come back.
  std::optional<TimeNs> tracking_again;
  for (const TrackSample& k : tracks) {
    if (seconds(k.t) >= kBlindAfterS + kBlindForS && k.state == flisp::msg::TRACK_TRACKING) {
      tracking_again = k.t;
      break;
    }
  }
  REQUIRE(tracking_again);
  std::optional<TimeNs> passing_again;
  for (const StatusSample& s : statuses) {
    if (s.t > *tracking_again && !s.hold) {
      passing_again = s.t;
      break;
    }
  }
  REQUIRE(passing_again);
  std::cout << "blinded mission: tracking again at " << seconds(*tracking_again) << " s, setpoints pass again at "
            << seconds(*passing_again) << " s\n";
}
