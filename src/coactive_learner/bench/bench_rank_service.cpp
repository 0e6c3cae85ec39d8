// The rank service round trip with 100 trajectories (SPEC 7, target <= 15 ms): a client calls
// /coactive_learner/rank on a learner_node process over loopback TCP (serialize, send, validate, featurise, score,
// order, answer), beside the same round trip to a second learner_node running the straightforward reference feature
// code (~reference_features: FCL for every waypoint-object pair without culling, naive DFT), and beside the
// in-process LearnerService::rank alone (no ROS) to show what the transport costs. node_cpu_ms is the CPU time the
// learner_node process spent per call (user + system), which the machine's load does not inflate.
//
// Starts what it needs: a private rosmaster on a free loopback port and the two learner_node processes (from the
// directory of this binary), each with a fresh store under /tmp; all are stopped and removed at exit.
// Trajectories: the synthetic grocery counter and 100 synthetic 30-waypoint carries of the learner's tests.
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <coactive_msgs/RankTrajectories.h>
#include <coactive_msgs/SubmitFeedback.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "coactive_learner/learner_service.h"
#include "coactive_learner/names.h"
#include "coactive_ros/conversions.h"
#include "synthetic.h"

namespace coactive {
namespace {

namespace fs = std::filesystem;
constexpr int kTrajectories = 100;

struct Fixture {
  Scene scene;
  std::vector<Trajectory> trajectories;
  coactive_msgs::RankTrajectories request;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture out;
    out.scene = synthetic::groceryScene(synthetic::Held::kCupOfWater);
    out.trajectories = synthetic::candidates(out.scene, kTrajectories, 2024);
    for (Trajectory& t : out.trajectories) t.waypoints[0].positions = out.scene.start;
    out.request.request.profile = "bench@baxter";
    out.request.request.scene = conversions::toMsg(out.scene);
    for (const Trajectory& t : out.trajectories) out.request.request.trajectories.push_back(conversions::toMsg(t));
    return out;
  }();
  return f;
}

std::vector<pid_t>& children() {
  static std::vector<pid_t> pids;
  return pids;
}
std::vector<std::string>& storeDirs() {
  static std::vector<std::string> dirs;
  return dirs;
}

int freePort() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  int port = -1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  ::close(fd);
  return port;
}

pid_t spawn(const std::vector<std::string>& argv) {
  pid_t pid = ::fork();
  if (pid == 0) {
    int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    _exit(127);
  }
  if (pid > 0) children().push_back(pid);
  return pid;
}

/// Waits up to `seconds` for `pid` to exit; false if it is still running.
bool exitedWithin(pid_t pid, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 100); ++i) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return true;
    ::usleep(10000);
  }
  return false;
}

void stopChildren() {
  // SIGINT first (a clean ROS shutdown); SIGKILL for a child that ignores it (a shell that ran us in the
  // background makes its children ignore SIGINT).
  for (auto it = children().rbegin(); it != children().rend(); ++it) ::kill(*it, SIGINT);
  for (pid_t pid : children()) {
    if (exitedWithin(pid, 5.0)) continue;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  children().clear();
  std::error_code ec;
  for (const std::string& dir : storeDirs()) fs::remove_all(dir, ec);
}

std::string startLearner(const std::string& node_dir, const std::string& name, bool reference, pid_t* pid) {
  std::string pattern = "/tmp/coactive_bench_rank_XXXXXX";
  if (!::mkdtemp(pattern.data())) return "";
  storeDirs().push_back(pattern);
  *pid = spawn({node_dir + "/learner_node", "__name:=" + name, "_store_dir:=" + pattern,
                std::string("_reference_features:=") + (reference ? "true" : "false")});
  return "/" + name + "/" + learner_names::kRankService;
}

/// CPU time (user + system) a process has used so far, in ms.
double processCpuMs(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
  }
  return 1000.0 * ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

void roundTrip(benchmark::State& state, const std::string& service, pid_t node) {
  const double node_cpu_before = processCpuMs(node);
  ros::NodeHandle nh;
  ros::ServiceClient client = nh.serviceClient<coactive_msgs::RankTrajectories>(service, true);
  coactive_msgs::RankTrajectories srv = fixture().request;
  for (auto _ : state) {
    srv.response = coactive_msgs::RankTrajectories::Response();
    if (!client.call(srv) || srv.response.status.code != coactive_msgs::Status::OK) {
      state.SkipWithError(("rank call failed: " + srv.response.status.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(srv.response.order.data());
  }
  state.counters["trajectories"] = kTrajectories;
  // The node's CPU per call does not depend on what else the machine runs (unlike the wall time).
  state.counters["node_cpu_ms"] =
      benchmark::Counter((processCpuMs(node) - node_cpu_before) / static_cast<double>(state.iterations()));
}

std::string g_service;
std::string g_reference_service;
pid_t g_node = 0;
pid_t g_reference_node = 0;

void BM_RankServiceRoundTrip(benchmark::State& state) { roundTrip(state, g_service, g_node); }
void BM_ReferenceRankServiceRoundTrip(benchmark::State& state) {
  roundTrip(state, g_reference_service, g_reference_node);
}

void BM_InProcessRankNoRos(benchmark::State& state) {
  std::string pattern = "/tmp/coactive_bench_rank_XXXXXX";
  ::mkdtemp(pattern.data());
  storeDirs().push_back(pattern);
  WeightStoreSettings store_settings;
  store_settings.dim_object = kObjectObjectDim;
  store_settings.dim_environment = kEnvironmentDim;
  auto store = WeightStore::open(pattern, store_settings);
  if (!store.ok()) {
    state.SkipWithError(store.status().toString().c_str());
    return;
  }
  LearnerService service(std::move(store).value(), LearnerServiceSettings());
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto ranked = service.rank("bench@baxter", f.scene, f.trajectories, false);
    if (!ranked.ok()) {
      state.SkipWithError(ranked.status().toString().c_str());
      break;
    }
    benchmark::DoNotOptimize(ranked->order.data());
  }
}

BENCHMARK(BM_RankServiceRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReferenceRankServiceRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_InProcessRankNoRos)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace coactive

int main(int argc, char** argv) {
  using namespace coactive;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const int port = freePort();
  const std::string master = "http://127.0.0.1:" + std::to_string(port);
  ::setenv("ROS_MASTER_URI", master.c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  const std::string node_dir = fs::canonical("/proc/self/exe").parent_path().string();
  spawn({"rosmaster", "--core", "-p", std::to_string(port)});
  int ros_argc = 1;
  ros::init(ros_argc, argv, "bench_rank_service", ros::init_options::NoSigintHandler);
  for (int i = 0; i < 100 && !ros::master::check(); ++i) ros::WallDuration(0.1).sleep();
  g_service = startLearner(node_dir, "coactive_learner", false, &g_node);
  g_reference_service = startLearner(node_dir, "coactive_learner_reference", true, &g_reference_node);
  bool up = ros::master::check() && ros::service::waitForService(g_service, ros::Duration(30)) &&
            ros::service::waitForService(g_reference_service, ros::Duration(30));
  if (up) {
    // Learned, non-zero weights on both nodes: one feedback each.
    for (const std::string& node : {std::string("/coactive_learner"), std::string("/coactive_learner_reference")}) {
      coactive_msgs::SubmitFeedback fb;
      fb.request.profile = "bench@baxter";
      fb.request.scene = fixture().request.request.scene;
      fb.request.shown = fixture().request.request.trajectories[0];
      fb.request.better = fixture().request.request.trajectories[1];
      up = up && ros::service::call(node + "/" + learner_names::kFeedbackService, fb) &&
           fb.response.status.code == coactive_msgs::Status::OK;
    }
  }
  benchmark::AddCustomContext("ros_master", master);
  if (!up) {
    std::fprintf(stderr, "bench_rank_service: could not start rosmaster and learner_node\n");
    stopChildren();
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  ros::shutdown();
  stopChildren();
  return 0;
}
