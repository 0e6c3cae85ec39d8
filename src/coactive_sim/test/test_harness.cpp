// Evaluation harness: candidate cache files, task suites and splits, and a small seeded end-to-end evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "coactive_core/scene_yaml.h"
#include "coactive_sim/candidate_cache.h"
#include "coactive_sim/evaluation.h"
#include "coactive_sim/report.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("coactive_sim_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

AttributeSet attrs(std::initializer_list<Attribute> list) {
  AttributeSet set;
  for (Attribute a : list) set.set(static_cast<int>(a));
  return set;
}

SceneObject box(const std::string& id, const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                std::initializer_list<Attribute> a = {}) {
  SceneObject o;
  o.id = id;
  o.type = id;
  o.shape = Shape::box(size.x(), size.y(), size.z());
  o.pose.translation() = centre;
  o.attributes = attrs(a);
  return o;
}

Scene baseScene(const std::string& id, const std::string& environment, const std::string& object,
                std::initializer_list<Attribute> held) {
  Scene s;
  s.id = id;
  s.frame_id = "base";
  s.robot = "synthetic";
  s.arm = "right";
  s.environment = environment;
  s.category = TaskCategory::kEnvironmentCentric;
  s.joint_names = {"j0", "j1"};
  s.start = Eigen::VectorXd::Zero(2);
  s.held.name = object;
  s.held.type = object;
  s.held.shape = Shape::cylinder(0.04, 0.1);
  s.held.attributes = attrs(held);
  s.goal.translation() = Eigen::Vector3d(0.6, 0.4, 0.1);
  SceneObject table = box("counter", {1.6, 1.6, 0.05}, {0.6, 0.0, -0.025});
  table.is_table = true;
  s.objects.push_back(table);
  return s;
}

/// 24 carries from (0.6, -0.4) to (0.6, 0.4): through x = 0.6 or bulging out to x = 0.95, tilted up to 0, 30, 60 or
/// 90 degrees, flat or with a 0.3 m hump.
std::vector<Trajectory> carries(const std::string& scene_id) {
  std::vector<Trajectory> out;
  int id = 0;
  for (double bulge : {0.0, 0.35}) {
    for (double tilt_deg : {0.0, 30.0, 60.0, 90.0}) {
      for (double hump : {0.0, 0.15, 0.3}) {
        Trajectory t;
        t.id = "c" + std::to_string(id++);
        t.scene_id = scene_id;
        t.generator = "synthetic";
        t.joint_names = {"j0", "j1"};
        for (int j = 0; j < 30; ++j) {
          const double u = j / 29.0;
          Waypoint w;
          w.time = 3.0 * u;
          w.positions = Eigen::Vector2d(0.1 * u, -0.1 * u);
          const double s = std::sin(M_PI * u);
          w.object.translation() = Eigen::Vector3d(0.6 + bulge * s, -0.4 + 0.8 * u, 0.1 + hump * s);
          w.object.linear() = Eigen::AngleAxisd(tilt_deg * M_PI / 180.0 * s, Eigen::Vector3d::UnitX()).matrix();
          w.tool = w.object;
          w.shoulder = Eigen::Vector3d(0.0, -0.3, 0.4);
          w.elbow = Eigen::Vector3d(0.3, -0.3, 0.3);
          w.wrist = w.object.translation() + Eigen::Vector3d(0.0, 0.0, 0.1);
          t.waypoints.push_back(w);
        }
        out.push_back(t);
      }
    }
  }
  return out;
}

/// Two synthetic tasks: a cup of water past a laptop, and a knife past a person.
std::vector<EvalTask> syntheticTasks(const EvalSettings& settings) {
  FeatureExtractor extractor;
  std::vector<EvalTask> tasks;
  {
    TaskInfo info;
    info.setting = "synthetic";
    info.name = "cup_laptop";
    info.scene = baseScene("synthetic/cup_laptop", "counter_a", "cup", {Attribute::kLiquid});
    info.scene.objects.push_back(box("laptop", {0.2, 0.3, 0.02}, {0.6, 0.0, 0.01}, {Attribute::kElectronic}));
    info.environment = "counter_a";
    info.object = "cup";
    Result<EvalTask> t = makeEvalTask(info, carries(info.scene.id), {}, settings, extractor);
    EXPECT_TRUE(t.ok()) << t.status().message;
    tasks.push_back(t.value());
  }
  {
    TaskInfo info;
    info.setting = "synthetic";
    info.name = "knife_person";
    info.scene = baseScene("synthetic/knife_person", "counter_b", "knife", {Attribute::kSharp});
    info.scene.category = TaskCategory::kHumanCentric;
    info.scene.held.shape = Shape::box(0.25, 0.03, 0.02);
    SceneObject person;
    person.id = "person";
    person.shape = Shape::cylinder(0.2, 1.7);
    person.pose.translation() = Eigen::Vector3d(0.12, 0.0, 0.4);  // the straight carry passes 0.15 m from them
    person.is_human = true;
    person.attributes = attrs({Attribute::kHuman});
    info.scene.objects.push_back(person);
    info.environment = "counter_b";
    info.object = "knife";
    Result<EvalTask> t = makeEvalTask(info, carries(info.scene.id), {}, settings, extractor);
    EXPECT_TRUE(t.ok()) << t.status().message;
    tasks.push_back(t.value());
  }
  return tasks;
}

TEST(CandidateCache, RoundTripAndDamageDetection) {
  const fs::path dir = tempDir("cache");
  const std::vector<Trajectory> trajectories = carries("synthetic/x");
  TaskInfo task;
  task.setting = "synthetic";
  task.name = "x";
  task.content_hash = 42;
  const std::string path = cachePath(dir.string(), task);
  const std::string key = cacheKey(task, CandidateSpec{}, 7);
  ASSERT_TRUE(writeCandidates(path, key, trajectories).ok());
  Result<CachedCandidates> back = readCandidates(path);
  ASSERT_TRUE(back.ok()) << back.status().message;
  EXPECT_EQ(back->key, key);
  ASSERT_EQ(back->trajectories.size(), trajectories.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory& a = trajectories[i];
    const Trajectory& b = back->trajectories[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.joint_names, b.joint_names);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
      EXPECT_EQ(a.waypoints[j].time, b.waypoints[j].time);
      EXPECT_EQ(a.waypoints[j].positions, b.waypoints[j].positions);
      EXPECT_TRUE(a.waypoints[j].object.isApprox(b.waypoints[j].object, 0.0));
      EXPECT_EQ(a.waypoints[j].wrist, b.waypoints[j].wrist);
    }
  }
  EXPECT_EQ(staleReason(key, task, 7), "");
  TaskInfo edited = task;
  edited.content_hash = 43;
  EXPECT_NE(staleReason(key, edited, 7), "");
  EXPECT_NE(staleReason(key, task, 8), "");
  EXPECT_NE(staleReason("task=x;hash=000000000000002a;robot=0000000000000007;count=80;seed=1;waypoints=30", task, 7),
            "");  // made before waypoint times were rounded to nanoseconds
  EXPECT_NE(
      staleReason("task=x;hash=000000000000002a;robot=0000000000000007;times=ns;count=80;seed=1;waypoints=30", task, 7),
      "");  // made before the generator mix was part of the key
  // Nanosecond times as ros::Duration carries them.
  EXPECT_EQ(toNanosecondTime(1.25), 1.25);
  EXPECT_NEAR(toNanosecondTime(0.1234567891234), 0.123456789, 1e-15);
  EXPECT_EQ(toNanosecondTime(2.9999999999), 3.0);
  EXPECT_NEAR(toNanosecondTime(-0.5000000004), -0.5, 1e-15);

  // A flipped byte and a truncated file are reported, not read.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << flipped;
  Result<CachedCandidates> damaged = readCandidates(path);
  ASSERT_FALSE(damaged.ok());
  EXPECT_NE(damaged.status().message.find("checksum"), std::string::npos);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
  EXPECT_FALSE(readCandidates(path).ok());
  EXPECT_NE(readCandidates((dir / "missing.cand").string()).status().message.find("make candidates"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(TaskSuite, LoadsSortedTaskFilesAndBuildsTheThreeSplits) {
  const fs::path dir = tempDir("suite") / "grocery";
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> tags = {
      {"env_a", "cup"}, {"env_a", "knife"}, {"env_b", "cup"}, {"env_b", "eggs"}};
  for (std::size_t i = 0; i < tags.size(); ++i) {
    Scene s = baseScene("grocery/t" + std::to_string(i), tags[i].first, tags[i].second, {});
    std::ofstream(dir / ("t" + std::to_string(3 - i) + ".yaml")) << sceneToYaml(s);
  }
  Result<std::vector<TaskInfo>> tasks = loadTaskSuite(dir.string());
  ASSERT_TRUE(tasks.ok()) << tasks.status().message;
  ASSERT_EQ(tasks->size(), 4u);
  EXPECT_EQ(tasks->at(0).name, "t0");
  EXPECT_EQ(tasks->at(0).setting, "grocery");
  EXPECT_EQ(tasks->at(0).object, "eggs");  // t0 was written from the last tag
  // Task 3 is (env_a, cup): same env + new object -> (env_a, knife); new env + same object -> (env_b, cup);
  // both new -> (env_b, eggs).
  auto names = [&](const std::vector<int>& idx) {
    std::vector<std::string> out;
    for (int i : idx) out.push_back(tasks->at(i).environment + "/" + tasks->at(i).object);
    return out;
  };
  EXPECT_EQ(names(trainingTasks(tasks.value(), 3, Split::kSameEnvNewObject)), std::vector<std::string>{"env_a/knife"});
  EXPECT_EQ(names(trainingTasks(tasks.value(), 3, Split::kNewEnvSameObject)), std::vector<std::string>{"env_b/cup"});
  EXPECT_EQ(names(trainingTasks(tasks.value(), 3, Split::kNewEnvNewObject)), std::vector<std::string>{"env_b/eggs"});

  std::ofstream(dir / "fixture_planner.yaml") << sceneToYaml(baseScene("grocery/fixture", "env_a", "cup", {}));
  ASSERT_EQ(loadTaskSuite(dir.string())->size(), 4u);  // fixtures are not suite tasks
  std::ofstream(dir / "broken.yaml") << "id: [unclosed\n";
  const Result<std::vector<TaskInfo>> broken = loadTaskSuite(dir.string());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message.find("broken.yaml"), std::string::npos);
  EXPECT_FALSE(loadTaskSuite((dir / "nowhere").string()).ok());
  fs::remove_all(dir.parent_path());
}

/// The files writeEvaluation writes and what the report says about the reference rows and the jnd users.
void checkOutputs(const EvalResults& a, const EvalSettings& settings, const std::vector<Table1Row>& table) {
  const fs::path dir = tempDir("outputs");
  ReportContext context;
  context.command = "test";
  ASSERT_TRUE(writeEvaluation(a, settings, context, (dir / "eval").string(), (dir / "raw").string()).ok());
  for (const char* file : {"eval/table1.csv", "eval/fig7.csv", "eval/fig8.csv", "eval/regret.csv",
                           "eval/informativeness.csv", "eval/user_study.csv", "eval/report.md", "raw/rounds.csv"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  std::ifstream report(dir / "eval/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(text.find("## The paper's claims on our benchmark"), std::string::npos);
  EXPECT_NE(text.find("all features beat each group alone"), std::string::npos);
  EXPECT_NE(text.find("Gap closed, (learner - random) / (s*-oracle - random): tpp "), std::string::npos);
  EXPECT_NE(text.find("## Table 1 with users who judge like people (protocol `jnd`)"), std::string::npos);
  EXPECT_NE(text.find("(jnd users)"), std::string::npos) << "claims judged with the jnd users too";
  EXPECT_NE(text.find("Against the noise-free labels the s* ranking scores 1.000 or more"), std::string::npos);
  // The jnd users' Table 1 differs from the paper users' (they judge differently) but the reference rows do not.
  const std::vector<Table1Row> jnd = computeTable1(a, settings.rounds, nullptr, -1, "jnd");
  auto mean_of = [](const std::vector<Table1Row>& rows, const std::string& ranker) {
    for (const Table1Row& r : rows) {
      if (r.ranker == ranker && r.category == "mean") return r.ndcg1;
    }
    return -1.0;
  };
  EXPECT_EQ(mean_of(jnd, "sstar_oracle"), mean_of(table, "sstar_oracle"));
  EXPECT_EQ(mean_of(jnd, "random"), mean_of(table, "random"));
  EXPECT_GE(mean_of(jnd, "tpp"), 0.0);
  std::ifstream table1_csv(dir / "eval/table1.csv");
  const std::string csv((std::istreambuf_iterator<char>(table1_csv)), {});
  EXPECT_NE(csv.find(",jnd\n"), std::string::npos);
  EXPECT_NE(text.find("feedbacks (the ranking of round"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Evaluation, SmallSeededRunTppNdcgRises) {
  EvalSettings settings;
  settings.tie_seed = 3;  // its fixed permutation puts a poor candidate on top in both tasks (checked below)
  settings.rounds = 5;
  settings.seeds = {1, 2, 3};
  settings.threads = 2;
  settings.generalisation = false;
  settings.feedback_types = false;
  settings.user_study = false;
  const std::vector<EvalTask> tasks = syntheticTasks(settings);
  ASSERT_EQ(tasks.size(), 2u);
  // The expert must find both good and bad candidates here, or nDCG says nothing.
  for (const EvalTask& t : tasks) {
    const std::vector<int>& labels = t.profile_labels[t.expert];
    EXPECT_GE(*std::max_element(labels.begin(), labels.end()), 4) << t.info.name;
    EXPECT_LE(*std::min_element(labels.begin(), labels.end()), 2) << t.info.name;
  }
  const std::map<std::string, std::vector<EvalTask>> suites = {{"synthetic", tasks}};
  const RankerRegistry rankers = RankerRegistry::standard();
  int last_done = 0;
  const EvalResults a = runEvaluation(suites, rankers, settings, nullptr, [&](int done, int total) {
    EXPECT_LE(done, total);
    last_done = done;
  });
  EXPECT_EQ(last_done, 24);  // per protocol, task and seed: one for the rankers, one for MMP-online
  double start = 0.0, end = 0.0;
  int sessions = 0;
  for (const CurveRow& r : a.curves) {
    if (r.ranker != "tpp" || r.protocol != "paper") continue;
    if (r.round == 0) {
      start += r.ndcg1;
      ++sessions;
    }
    if (r.round == settings.rounds) end += r.ndcg1;
  }
  ASSERT_EQ(sessions, 6);
  start /= sessions;
  end /= sessions;
  ASSERT_LT(start, 0.4) << "the untrained start should be poor, or a rise says nothing";
  EXPECT_GT(end, start + 0.3) << "TPP nDCG@1 " << start << " -> " << end;

  // Every Table 1 ranker ran every session; MMP-online's C was chosen from the grid and reported under its name.
  ASSERT_EQ(a.mmp_c.count("synthetic"), 1u);
  std::map<std::string, int> sessions_of, jnd_sessions_of;
  for (const CurveRow& r : a.curves) {
    if (r.round == 0) ++(r.protocol == "paper" ? sessions_of : jnd_sessions_of)[r.ranker];
  }
  for (const char* name :
       {"random", "sstar_oracle", "tpp_ideal_feedback", "geometric", "geometric_generation", "manual", "mmp_online",
        "tpp", "tpp_standardised", "tpp_object_object", "tpp_robot", "tpp_object", "tpp_object_env"}) {
    EXPECT_EQ(sessions_of[name], 6) << name;
    EXPECT_EQ(jnd_sessions_of[name], 6) << name << ": every ranker runs with the jnd users too";
  }
  EXPECT_EQ(sessions_of.count("tpp_scaled"), 0u) << "no feature scales were set";
  EXPECT_EQ(jnd_sessions_of.count(RankerRegistry::mmpName(settings.mmp_c.front())), 0u) << "the grid is paper-only";
  // The reference rows: the s*-oracle ranks by the expert's s* in every round, so it never moves and (on these
  // seeded tasks) no TPP round beats it; random never learns either and stays well below it.
  std::map<std::string, std::map<int, double>> ndcg1_by_round;
  for (const CurveRow& r : a.curves) {
    if (r.protocol == "paper") ndcg1_by_round[r.ranker][r.round] += r.ndcg1 / 6.0;
  }
  for (const auto& [round, value] : ndcg1_by_round["sstar_oracle"]) {
    EXPECT_NEAR(value, ndcg1_by_round["sstar_oracle"][0], 1e-12) << "round " << round;
    EXPECT_GE(value + 1e-12, ndcg1_by_round["tpp"][round]) << "round " << round;
  }
  EXPECT_NEAR(ndcg1_by_round["random"][settings.rounds], ndcg1_by_round["random"][0], 1e-12);
  EXPECT_GT(ndcg1_by_round["sstar_oracle"][0], ndcg1_by_round["random"][0] + 0.2);
  // alpha = 1 feedback teaches TPP at least as well as the simulated users by the last round.
  EXPECT_GE(ndcg1_by_round["tpp_ideal_feedback"][settings.rounds] + 1e-12, ndcg1_by_round["tpp"][settings.rounds]);
  EXPECT_EQ(sessions_of[RankerRegistry::mmpName(settings.mmp_c.front())], 2 * settings.mmp_grid_seeds);

  // Same seeds, one thread: the same numbers in the same order.
  EvalSettings serial = settings;
  serial.threads = 1;
  const EvalResults b = runEvaluation(suites, rankers, serial, nullptr, nullptr);
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    ASSERT_EQ(a.curves[i].ranker, b.curves[i].ranker);
    ASSERT_EQ(a.curves[i].ndcg3, b.curves[i].ndcg3);
  }

  const std::vector<Table1Row> table = computeTable1(a, settings.rounds);
  bool found = false;
  for (const Table1Row& row : table) {
    if (row.ranker == "tpp" && row.category == "mean") {
      found = true;
      EXPECT_GT(row.ndcg1, start);
    }
  }
  EXPECT_TRUE(found);
  // After the last feedback (round `rounds` only): TPP's row is the mean of its last rankings, which computeTable1
  // with at_round reads instead of the mean over rounds.
  const std::vector<Table1Row> last = computeTable1(a, settings.rounds, nullptr, settings.rounds);
  const auto tpp_last = std::find_if(last.begin(), last.end(),
                                     [](const Table1Row& r) { return r.ranker == "tpp" && r.category == "mean"; });
  ASSERT_NE(tpp_last, last.end());
  EXPECT_NEAR(tpp_last->ndcg1, end, 1e-9) << "the synthetic suite has one category, so the mean is the round's mean";

  checkOutputs(a, settings, table);
}

TEST(Evaluation, UserStudyAndFeedbackTypesOnSyntheticTasks) {
  EvalSettings settings;
  settings.rounds = 5;
  settings.feedback_type_rounds = 6;
  settings.seeds = {1, 2};
  settings.study_seeds = 1;
  settings.table1 = false;
  settings.generalisation = false;
  const std::vector<EvalTask> tasks = syntheticTasks(settings);
  const EvalResults r = runEvaluation({{"synthetic", tasks}}, RankerRegistry::standard(), settings, nullptr, nullptr);
  ASSERT_EQ(r.study.size(), 2 * userProfiles().size() * tasks.size());  // both protocols
  for (const StudyRow& row : r.study) {
    EXPECT_GE(row.self_score, 1.0);
    EXPECT_LE(row.self_score, 5.0);
    EXPECT_GE(row.cross_score, 1.0);
    EXPECT_LE(row.cross_score, 5.0);
    EXPECT_LE(row.rerank, settings.study_max_rounds);
    EXPECT_EQ(row.correction, 0);  // no planner backend
  }
  ASSERT_EQ(r.informativeness.size(), 6u);  // three strategies, two protocols
  std::map<std::string, Informativeness> paper;
  for (const InformativenessRow& info : r.informativeness) {
    EXPECT_GT(info.summary.rounds, 0) << info.feedback;
    if (info.protocol == "paper") {
      EXPECT_GT(info.summary.alpha, 0.0) << info.feedback;
      paper[info.feedback] = info.summary;
    }
  }
  // Here the seeded tie order already puts the best candidate on top: the paper's users click a worse one anyway
  // (and then have to repair it), the jnd users mostly leave it alone.
  for (const InformativenessRow& info : r.informativeness) {
    if (info.protocol != "jnd") continue;
    ASSERT_TRUE(paper.count(info.feedback));
    EXPECT_LT(info.summary.feedbacks, paper[info.feedback].feedbacks) << info.feedback;
    EXPECT_LE(info.summary.worse_feedback_share, paper[info.feedback].worse_feedback_share) << info.feedback;
  }
}

}  // namespace
}  // namespace sim
}  // namespace coactive
