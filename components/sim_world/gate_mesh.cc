#include "components/sim_world/gate_mesh.h"

#include <algorithm>
#include <vector>

namespace flisp::sim {

namespace {

// Laterals closer than this make no column.
constexpr double kMinColumnWidthM = 1e-6;

// A chain of the ring polygon with increasing lateral, as a function h(l).
class Chain {
 public:
  explicit Chain(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {}
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double height_at(double lateral_m) const {
    if (lateral_m <= points_.front().x()) return points_.front().y();
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const Eigen::Vector2d& a = points_[i - 1];
      const Eigen::Vector2d& b = points_[i];
      if (lateral_m <= b.x()) {
        const double width = b.x() - a.x();
        return width <= 0.0 ? b.y() : a.y() + (b.y() - a.y()) * (lateral_m - a.x()) / width;
      }
    }
    return points_.back().y();
  }

 private:
  std::vector<Eigen::Vector2d> points_;
};

// The ring split at its leftmost and rightmost points into the lower chain
// (through the floor) and the upper chain (through the crown).
std::pair<Chain, Chain> split_ring(const std::vector<Eigen::Vector2d>& ring) {
  const auto by_lateral = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x();
  };
  const std::size_t n = ring.size();
  const std::size_t leftmost = std::min_element(ring.begin(), ring.end(), by_lateral) - ring.begin();
  const std::size_t rightmost = std::max_element(ring.begin(), ring.end(), by_lateral) - ring.begin();
  // The ring is counter-clockwise in (l, h): from the leftmost point onwards it
  // runs along the bottom to the rightmost point, then back over the top.
  std::vector<Eigen::Vector2d> lower, upper;
  for (std::size_t i = leftmost;; i = (i + 1) % n) {
    lower.push_back(ring[i]);
    if (i == rightmost) break;
  }
  for (std::size_t i = rightmost;; i = (i + 1) % n) {
    upper.push_back(ring[i]);
    if (i == leftmost) break;
  }
  std::reverse(upper.begin(), upper.end());
  return {Chain(std::move(lower)), Chain(std::move(upper))};
}

}  // namespace

void add_gate_mesh(const Gate& gate, const Centreline& centreline, const SectionProfile& profile,
                   const SectionProfile::Ring& ring, MeshWriter* writer) {
  const auto [lower, upper] = split_ring(ring.points);
  const double silt = profile.silt_m();
  const double upstream = gate.station_m;
  const double downstream = gate.station_m + gate.thickness_m;
  const bool open = gate.opening_width_m > 0.0;
  // Lateral offsets of the opening's sides (positive to the left).
  const double right_side = gate.opening_lateral_m - 0.5 * gate.opening_width_m;
  const double left_side = gate.opening_lateral_m + 0.5 * gate.opening_width_m;
  const double lintel = profile.floor_height(0.0) + gate.opening_height_m;

  auto vertex = [&](double station, double lateral, double height) {
    return writer->add_vertex(centreline.to_world(station, lateral, height - silt));
  };
  const Eigen::Vector2d up_t = centreline.plan_tangent(upstream);
  const Eigen::Vector2d down_t = centreline.plan_tangent(downstream);
  const Eigen::Vector3d facing_upstream(-up_t.x(), -up_t.y(), 0.0);
  const Eigen::Vector3d facing_downstream(down_t.x(), down_t.y(), 0.0);

  // Each face in vertical columns between consecutive laterals of the ring and the opening.
  std::vector<double> laterals;
  for (const Eigen::Vector2d& p : lower.points()) laterals.push_back(p.x());
  for (const Eigen::Vector2d& p : upper.points()) laterals.push_back(p.x());
  if (open) {
    laterals.push_back(right_side);
    laterals.push_back(left_side);
  }
  std::sort(laterals.begin(), laterals.end());
  for (std::size_t i = 1; i < laterals.size(); ++i) {
    const double l0 = laterals[i - 1], l1 = laterals[i];
    if (l1 - l0 < kMinColumnWidthM) continue;
    const double middle = 0.5 * (l0 + l1);
    const bool above_opening = open && middle > right_side && middle < left_side;
    const double bottom0 = above_opening ? lintel : lower.height_at(l0);
    const double bottom1 = above_opening ? lintel : lower.height_at(l1);
    for (const auto& [station, facing] :
         {std::pair{upstream, facing_upstream}, std::pair{downstream, facing_downstream}}) {
      writer->add_quad(vertex(station, l0, bottom0), vertex(station, l1, bottom1),
                       vertex(station, l1, upper.height_at(l1)),
                       vertex(station, l0, upper.height_at(l0)), Surface::kGate, facing);
    }
  }
  if (!open) return;

  // The opening's sides face into it; its lintel faces down.
  const Eigen::Vector2d normal(-up_t.y(), up_t.x());  // to the left
  const Eigen::Vector3d facing_left(normal.x(), normal.y(), 0.0);
  for (const auto& [lateral, facing] :
       {std::pair{right_side, facing_left}, std::pair{left_side, Eigen::Vector3d(-facing_left)}}) {
    const double bottom = lower.height_at(lateral);
    writer->add_quad(vertex(upstream, lateral, bottom), vertex(upstream, lateral, lintel),
                     vertex(downstream, lateral, lintel), vertex(downstream, lateral, bottom),
                     Surface::kGate, facing);
  }
  writer->add_quad(vertex(upstream, right_side, lintel), vertex(upstream, left_side, lintel),
                   vertex(downstream, left_side, lintel), vertex(downstream, right_side, lintel),
                   Surface::kGate, Eigen::Vector3d(0.0, 0.0, -1.0));
}

}  // namespace flisp::sim
