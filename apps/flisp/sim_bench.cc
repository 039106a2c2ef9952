#include "apps/flisp/sim_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>

#include <Eigen/Geometry>

#include "apps/flisp/number_option.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_model.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"
#include "tests/bench/bench_machine.h"

namespace flisp::apps {

namespace {

using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: flisp bench sim [--frames N] [--threads N] [--world FILE]\n"
    "  the simulated OS1-64 (Embree ray caster + sensor model + organized cloud): N 64 x 1024\n"
    "  sweeps from poses spread along the tunnel, 1.1 m above the floor.\n"
    "  Prints mesh and BVH build times, triangles, frames/s, rays/s, per-frame p50/p99, and\n"
    "  PASS/MISS for >= 20 frames/s (twice the 10 Hz sensor rate) on one thread.\n"
    "options:\n"
    "  --frames N    sweeps measured (default 200), after 5 warm-up sweeps\n"
    "  --threads N   ray-casting threads (sim/os1_lidar's `threads`; default 1, the target's)\n"
    "  --world FILE  world file (default: config/worlds/field_site.yaml, the 1.2 km tunnel,\n"
    "                from the working directory or $FLISP_SOURCE_DIR)\n";

constexpr double kTargetFramesPerSecond = 20.0;
constexpr int kWarmupFrames = 5;
constexpr char kDefaultWorld[] = "config/worlds/field_site.yaml";

// CPU time of this process (the caster's threads included): what the cores
// deliver, whatever else the machine runs.
double process_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string default_world() {
  if (std::ifstream(kDefaultWorld).good()) return kDefaultWorld;
  if (const char* source = std::getenv("FLISP_SOURCE_DIR")) {
    const std::string path = std::string(source) + "/" + kDefaultWorld;
    if (std::ifstream(path).good()) return path;
  }
  return "";
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const std::size_t i = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  return values[i];
}

std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

// The vehicle at `station`, on the floor centreline facing along it, driving at 1 m/s.
sim::VehicleMotion vehicle_at(const sim::WorldQueries& queries, double station, int64_t stamp_ns) {
  sim::VehicleMotion vehicle;
  const Eigen::Vector3d tangent = queries.centreline_tangent(station);
  vehicle.pose.translation() = queries.centreline_point(station);
  vehicle.pose.linear() =
      Eigen::AngleAxisd(std::atan2(tangent.y(), tangent.x()), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  vehicle.stamp_ns = stamp_ns;
  vehicle.linear_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  return vehicle;
}

int run(const std::string& world_path, uint64_t frames, uint64_t threads) {
  auto start = Clock::now();
  const sim::World world = sim::load_world_file(world_path);
  const sim::TriangleMesh mesh = sim::build_world_mesh(world);
  const double mesh_s = seconds_since(start);
  start = Clock::now();
  const sim::RayCaster caster(mesh, threads);
  const double bvh_s = seconds_since(start);
  const sim::WorldQueries queries(world);

  sim::Os1Config config;  // the component's defaults: mount, body box, noise, dropouts
  config.mount.translation() = Eigen::Vector3d(0.3, 0.0, 1.1);
  config.body_centre = Eigen::Vector3d(0.0, 0.0, 0.5);
  config.body_half_extents = Eigen::Vector3d(0.6, 0.4, 0.5);
  config.dropout_probability = 0.001;
  const sim::Os1Model model(config);
  const std::vector<int> shifts = config.beams.destagger_shifts(config.columns);
  const std::size_t rays_per_frame = config.beams.beams() * static_cast<std::size_t>(config.columns);

  const double length = world.end_station_m();
  const double first = std::min(5.0, length / 2), last = std::max(first, length - 5.0);
  std::vector<double> frame_ms;
  std::size_t valid = 0;
  double measured_s = 0.0;
  double cpu_s = 0.0;
  for (uint64_t i = 0; i < frames + kWarmupFrames; ++i) {
    const double station = first + (last - first) * static_cast<double>(i) / (frames + kWarmupFrames);
    const int64_t stamp_ns = static_cast<int64_t>(i) * 100'000'000;
    const auto frame_start = Clock::now();
    const double cpu_start = process_cpu_s();
    sim::DynamicScene scene;
    scene.people = sim::people_at(world, stamp_ns * 1e-9);
    const sim::Os1Scan scan = model.scan(caster, scene, vehicle_at(queries, station, stamp_ns), stamp_ns, i);
    const msg::PointCloud cloud = sim::to_point_cloud(scan, shifts, "os_lidar");
    const double elapsed = seconds_since(frame_start);
    if (i < kWarmupFrames) continue;
    measured_s += elapsed;
    cpu_s += process_cpu_s() - cpu_start;
    frame_ms.push_back(elapsed * 1e3);
    for (const sim::Os1Return& pixel : scan.returns) valid += pixel.valid();
  }

  const double fps = frames / measured_s;
  std::ifstream loadavg("/proc/loadavg");
  std::string load1, load5, load15;
  loadavg >> load1 >> load5 >> load15;
  std::cout << "# flisp bench sim\n\n- " << bench::utc_now() << ", " << bench::machine_text()
            << ", load average " << load1 << " " << load5 << " " << load15
            << "\n- world: " << world_path << " (" << world.name << ", " << fixed(length, 1)
            << " m)\n- mesh: " << mesh.triangles.size() << " triangles, " << mesh.vertices.size()
            << " vertices, built in " << fixed(mesh_s * 1e3, 1) << " ms; Embree BVH in "
            << fixed(bvh_s * 1e3, 1) << " ms\n- sensor: OS1-64, " << config.columns
            << " columns, " << rays_per_frame << " rays a frame; " << frames << " frames on " << threads << " ray-casting thread(s), "
            << "stations " << fixed(first, 1) << " to " << fixed(last, 1) << " m; returns valid: "
            << fixed(100.0 * valid / (static_cast<double>(frames) * rays_per_frame), 1) << " %\n\n"
            << "| measure | value |\n|---|---|\n"
            << "| frames/s | " << fixed(fps, 1) << " |\n"
            << "| frames/s of CPU time | " << fixed(frames / cpu_s, 1) << " |\n"
            << "| rays/s | " << fixed(fps * rays_per_frame / 1e6, 2) << " M |\n"
            << "| frame p50 | " << fixed(quantile(frame_ms, 0.5), 2) << " ms |\n"
            << "| frame p99 | " << fixed(quantile(frame_ms, 0.99), 2) << " ms |\n"
            << "| frame max | " << fixed(*std::max_element(frame_ms.begin(), frame_ms.end()), 2) << " ms |\n\n"
            << "## Target\n\n| target | measured | |\n|---|---|---|\n"
            << "| >= " << kTargetFramesPerSecond << " frames/s on one thread (wall time) | ";
  if (threads == 1) {
    std::cout << fixed(fps, 1) << " frames/s | " << (fps >= kTargetFramesPerSecond ? "PASS" : "MISS");
  } else {
    std::cout << "not measured (--threads " << threads << ") | ";
  }
  std::cout << " |\n\n"
            << "bench sim: complete, " << frames << " frames\n";
  return kExitOk;
}

}  // namespace

int sim_bench(const Args& args) {
  uint64_t frames = 200;
  uint64_t threads = 1;
  std::string world_path;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kUsage;
      return kExitOk;
    } else if (args[i] == "--frames" && i + 1 < args.size()) {
      const std::string& text = args[++i];
      if (!parse_number(text, 1'000'000, frames) || frames < 1) {
        std::cerr << "flisp bench: --frames '" << text << "' must be an integer 1..1000000\n";
        return kExitUsage;
      }
    } else if (args[i] == "--threads" && i + 1 < args.size()) {
      const std::string& text = args[++i];
      if (!parse_number(text, 64, threads) || threads < 1) {
        std::cerr << "flisp bench: --threads '" << text << "' must be an integer 1..64\n";
        return kExitUsage;
      }
    } else if (args[i] == "--world" && i + 1 < args.size()) {
      world_path = args[++i];
    } else {
      std::cerr << "flisp bench: unexpected argument '" << args[i] << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }
  if (world_path.empty()) world_path = default_world();
  if (world_path.empty()) {
    std::cerr << "flisp bench sim: no " << kDefaultWorld
              << " in the working directory or $FLISP_SOURCE_DIR; give --world FILE\n";
    return kExitUsage;
  }
  try {
    return run(world_path, frames, threads);
  } catch (const sim::WorldError& error) {
    std::cerr << "flisp bench sim: " << error.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace flisp::apps
