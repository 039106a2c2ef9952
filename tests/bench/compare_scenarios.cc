#include "tests/bench/compare_scenarios.h"

#include <cmath>

namespace flisp::bench {

const std::vector<CompareScenario>& table1_scenarios() {
  // Station ranges: from the world's UGV start to where the feature (bend,
  // people, gate) is still ahead within the 25-50 m horizons. The paper's
  // figures are Table I's.
  static const std::vector<CompareScenario> scenarios = {
      {1, "Normal straight segment", {"config/worlds/straight.yaml"}, 10, 40, 0,
       {3.50, 0.57, 2.38, 2.03, 51.57, 51.51}},
      {2, "Normal curved segment", {"config/worlds/left_turn.yaml", "config/worlds/right_turn.yaml"}, 8, 40, 0,
       {5.06, 0.11, 17.14, 15.62, 62.05, 61.93}},
      {3, "Normal consecutive curved segments", {"config/worlds/consecutive_curves.yaml"}, 5, 40, 0,
       {4.88, 0.11, 13.43, 12.42, 57.39, 56.66}},
      {4, "Straight segment, single obstacle", {"config/worlds/straight_one_person.yaml"}, 10, 28, 0,
       {6.21, 0.10, 11.93, 10.38, 52.20, 51.90}},
      {5, "Straight segment, multiple obstacles", {"config/worlds/straight_several_people.yaml"}, 10, 28, 0,
       {6.61, 0.11, 20.69, 20.38, 66.47, 64.45}},
      {6, "Curved segment, single obstacle", {"config/worlds/curve_one_person.yaml"}, 20, 42, 0,
       {8.75, 0.13, 11.76, 10.04, 51.55, 51.23}},
      {7, "Curved segment, multiple obstacles", {"config/worlds/curve_several_people.yaml"}, 15, 40, 0,
       {7.82, 0.14, 20.07, 19.18, 74.89, 72.17}},
      {8, "Sluice gate segment (forward)", {"config/worlds/sluice_gate.yaml"}, 20, 45, 0,
       {4.32, 1.54, 3.58, 4.68, 49.98, 50.25}},
      {9, "Sluice gate segment (reverse)", {"config/worlds/sluice_gate_reverse.yaml"}, 75, 100, M_PI,
       {4.50, 1.41, 6.38, 7.40, 50.18, 50.69}},
  };
  return scenarios;
}

const char* planner_key(int planner) {
  static const char* keys[] = {"flisp", "astar", "rrt_star"};
  return keys[planner];
}

const char* planner_label(int planner) {
  static const char* labels[] = {"FLISP (I)", "grid A* (III)", "Informed RRT* (II)"};
  return labels[planner];
}

const PaperTable3& paper_table3(int planner) {
  static const PaperTable3 methods[] = {
      {100.0, 0.016, 1.03, 7.05, 4.26, 1.37, 0.41, 39.7},
      {99.6, 6.068, 1.02, 49.93, 8.01, 8.72, 1.20, 1037.3},
      {98.5, 9.638, 1.42, 6492.61, 2973.8, 11.18, 3.94, 760.5},
  };
  return methods[planner];
}

}  // namespace flisp::bench
