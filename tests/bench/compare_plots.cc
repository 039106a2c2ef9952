#include "tests/bench/compare_plots.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace flisp::bench {

namespace {

// Times from 10 us to 10 s on a log axis cover all three planners.
constexpr double kLogMinMs = 0.01;
constexpr double kLogMaxMs = 10000.0;

const cv::Scalar kPlannerColour[kPlannerCount] = {{60, 160, 40}, {200, 90, 20}, {30, 120, 240}};  // BGR
const cv::Scalar kUavColour{180, 40, 180};
const cv::Scalar kBlack{0, 0, 0};
const cv::Scalar kGrey{150, 150, 150};
const cv::Scalar kWhite{255, 255, 255};

double log_x(double ms, double left, double width) {
  const double clamped = std::clamp(ms, kLogMinMs, kLogMaxMs);
  return left + width * (std::log10(clamped) - std::log10(kLogMinMs)) /
                    (std::log10(kLogMaxMs) - std::log10(kLogMinMs));
}

void label(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.45,
           const cv::Scalar& colour = kBlack) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// Decades and their labels under a log axis spanning [left, left + width].
void log_axis(cv::Mat& image, int left, int width, int top, int bottom) {
  for (double ms = kLogMinMs; ms <= kLogMaxMs * 1.001; ms *= 10.0) {
    const int x = static_cast<int>(log_x(ms, left, width));
    cv::line(image, {x, top}, {x, bottom}, {225, 225, 225}, 1);
    const std::string text = ms < 1.0 ? (ms < 0.1 ? "0.01" : "0.1") : std::to_string(static_cast<long>(ms));
    label(image, text + " ms", {x - 18, bottom + 16}, 0.4);
  }
}

std::vector<double> times(const std::vector<FrameResult>& frames, int planner) {
  std::vector<double> out;
  for (const FrameResult& f : frames) out.push_back(f.planners[static_cast<std::size_t>(planner)].time_ms);
  return out;
}

void save(const cv::Mat& image, const std::string& directory, const std::string& name,
          std::vector<std::string>& written) {
  const std::string path = directory + "/" + name;
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
  written.push_back(name);
}

// Fig. 16 style: per row (scenario) and planner, the p25-p75 box, the min-max
// whisker, every sample as a dot, the median as a white dot, the mean as a red bar.
cv::Mat distributions(const CompareResults& results, const CompareSummary& summary) {
  const int left = 300, width = 900, row_h = 54, top = 40;
  const std::size_t rows = summary.scenarios.size() + 1;
  cv::Mat image(top + static_cast<int>(rows) * row_h + 60, left + width + 40, CV_8UC3, kWhite);
  label(image, "Runtime per frame, log axis: box p25-p75, whisker min-max, white dot median, red bar mean",
        {10, 22}, 0.5);
  log_axis(image, left, width, top, top + static_cast<int>(rows) * row_h);
  for (std::size_t r = 0; r < rows; ++r) {
    const bool tunnel = r == summary.scenarios.size();
    const std::vector<FrameResult>& frames = tunnel ? results.tunnel.frames : summary.scenarios[r].result->frames;
    const std::string name = tunnel ? "tunnel 1.2 km" : std::to_string(summary.scenarios[r].result->scenario->number) +
                                                            " " + summary.scenarios[r].result->scenario->name;
    const int y0 = top + static_cast<int>(r) * row_h;
    label(image, name.substr(0, 42), {6, y0 + row_h / 2 + 4}, 0.4);
    cv::line(image, {left, y0 + row_h}, {left + width, y0 + row_h}, {235, 235, 235}, 1);
    for (int p = 0; p < kPlannerCount; ++p) {
      const std::vector<double> t = times(frames, p);
      if (t.empty()) continue;
      const Stats s = stats_of(t);
      const int y = y0 + 12 + p * 15;
      const auto x = [&](double ms) { return static_cast<int>(log_x(ms, left, width)); };
      cv::line(image, {x(s.min), y}, {x(s.max), y}, kPlannerColour[p], 1);
      cv::rectangle(image, {x(s.p25), y - 5}, {std::max(x(s.p75), x(s.p25) + 1), y + 5}, kPlannerColour[p], cv::FILLED);
      for (double v : t) cv::circle(image, {x(v), y + 7}, 1, kPlannerColour[p], cv::FILLED);
      cv::line(image, {x(s.mean), y - 7}, {x(s.mean), y + 7}, {0, 0, 230}, 2);
      cv::circle(image, {x(s.median), y}, 3, kWhite, cv::FILLED);
      cv::circle(image, {x(s.median), y}, 3, kBlack, 1);
    }
  }
  const int ly = top + static_cast<int>(rows) * row_h + 40;
  for (int p = 0; p < kPlannerCount; ++p) {
    cv::rectangle(image, {left + p * 220, ly - 10}, {left + p * 220 + 20, ly}, kPlannerColour[p], cv::FILLED);
    label(image, planner_label(p), {left + p * 220 + 26, ly});
  }
  return image;
}

// Histograms of one set of frames, a panel per planner, 15 bins a decade.
cv::Mat histograms(const std::vector<FrameResult>& frames, const std::string& title) {
  const int left = 170, width = 900, panel_h = 110, top = 40, bins = 90;
  cv::Mat image(top + kPlannerCount * panel_h + 40, left + width + 30, CV_8UC3, kWhite);
  label(image, title, {10, 24}, 0.55);
  log_axis(image, left, width, top, top + kPlannerCount * panel_h);
  for (int p = 0; p < kPlannerCount; ++p) {
    std::vector<int> counts(bins, 0);
    const std::vector<double> t = times(frames, p);
    for (double v : t) {
      const double f = (log_x(v, 0, 1.0));
      ++counts[std::min(bins - 1, static_cast<int>(f * bins))];
    }
    const int peak = std::max(1, *std::max_element(counts.begin(), counts.end()));
    const int base = top + (p + 1) * panel_h - 8;
    label(image, planner_label(p), {8, base - panel_h / 2}, 0.45, kPlannerColour[p]);
    const Stats s = stats_of(t);
    label(image, "median " + std::to_string(s.median).substr(0, 7) + " ms", {8, base - panel_h / 2 + 18}, 0.4);
    cv::line(image, {left, base}, {left + width, base}, kGrey, 1);
    for (int b = 0; b < bins; ++b) {
      if (counts[b] == 0) continue;
      const int x0 = left + width * b / bins, x1 = left + width * (b + 1) / bins - 1;
      const int h = (panel_h - 20) * counts[b] / peak;
      cv::rectangle(image, {x0, base - h}, {std::max(x0 + 1, x1), base}, kPlannerColour[p], cv::FILLED);
    }
  }
  return image;
}

// Plan view of a scenario's first trial: lining and floor edges, people, gates,
// the three UGV paths and the UAV's.
cv::Mat path_plot(const ScenarioResult& scenario) {
  const PlotTrial& plot = scenario.plot;
  const CompareWorld::Outline& o = plot.outline;
  Eigen::Vector2d lo = plot.vehicle, hi = plot.vehicle;
  for (const auto* line : {&o.wall_left, &o.wall_right}) {
    for (const Eigen::Vector2d& p : *line) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const int w = 1200, h = 700, margin = 40;
  const double scale = std::min((w - 2 * margin) / std::max(1.0, hi.x() - lo.x()),
                                (h - 2 * margin - 40) / std::max(1.0, hi.y() - lo.y()));
  cv::Mat image(h, w, CV_8UC3, kWhite);
  // World x to the right, y up, the tunnel centred in the space under the legend.
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(w / 2 + (p.x() - mid.x()) * scale),
                     static_cast<int>((h + 40) / 2 - (p.y() - mid.y()) * scale));
  };
  const auto polyline = [&](const std::vector<Eigen::Vector2d>& line, const cv::Scalar& colour, int thickness) {
    for (std::size_t i = 1; i < line.size(); ++i) cv::line(image, px(line[i - 1]), px(line[i]), colour, thickness, cv::LINE_AA);
  };
  polyline(o.wall_left, kBlack, 2);
  polyline(o.wall_right, kBlack, 2);
  polyline(o.floor_left, kGrey, 1);
  polyline(o.floor_right, kGrey, 1);
  for (const auto& gate : o.gates) {
    std::vector<cv::Point> quad;
    for (const Eigen::Vector2d& p : gate) quad.push_back(px(p));
    cv::fillConvexPoly(image, quad, {90, 90, 90});
  }
  for (const auto& person : o.people) {
    cv::circle(image, px(person.centre), std::max(2, static_cast<int>(person.radius_m * scale)), {0, 0, 220}, cv::FILLED);
  }
  polyline(plot.uav_path, kUavColour, 1);
  for (int p = kPlannerCount - 1; p >= 0; --p) {
    polyline(plot.paths[p], kPlannerColour[p], 2);
    for (const Eigen::Vector2d& q : plot.paths[p]) cv::circle(image, px(q), 2, kPlannerColour[p], cv::FILLED);
  }
  cv::circle(image, px(plot.vehicle), 5, kBlack, cv::FILLED);
  const CompareScenario& sc = *scenario.scenario;
  const FramePose& pose = scenario.frames.front().pose;
  label(image, "Scenario " + std::to_string(sc.number) + ": " + sc.name + " (" + scenario.frames.front().world +
                   ", station " + std::to_string(pose.station_m).substr(0, 5) + " m), trial 0, plan view",
        {10, 22}, 0.5);
  int x = 10;
  for (int p = 0; p < kPlannerCount; ++p) {
    cv::line(image, {x, 42}, {x + 24, 42}, kPlannerColour[p], 3);
    label(image, planner_label(p), {x + 30, 47});
    x += 220;
  }
  cv::line(image, {x, 42}, {x + 24, 42}, kUavColour, 2);
  label(image, "UAV (on FLISP's path)", {x + 30, 47});
  label(image, "black: lining at the springline; grey: floor edge (30 deg); red: people; dark: gate", {10, h - 12}, 0.4);
  return image;
}

}  // namespace

std::vector<std::string> write_plots(const CompareResults& results, const CompareSummary& summary,
                                     const std::string& directory) {
  std::vector<std::string> written;
  save(distributions(results, summary), directory, "runtime_distributions.png", written);
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    const std::string n = std::to_string(s.result->scenario->number);
    save(histograms(s.result->frames, "Scenario " + n + ": " + s.result->scenario->name +
                                          ", runtime per frame (log axis)"),
         directory, "runtime_s" + n + ".png", written);
    if (!s.result->frames.empty()) save(path_plot(*s.result), directory, "paths_s" + n + ".png", written);
  }
  if (!results.tunnel.frames.empty()) {
    save(histograms(results.tunnel.frames, "Tunnel 1.2 km, runtime per frame (log axis)"), directory,
         "runtime_tunnel.png", written);
  }
  return written;
}

}  // namespace flisp::bench
