// CI's check of the evaluation (issue 8): runs the quick evaluation once — what
// `gridgaze-eval --quick` runs, on the report seed set's first seed (1) — and fails when a
// headline result regresses past the bound written next to it. The bounds leave margin for the
// float differences between compilers and sanitizer builds (the world's percepts differ in the
// last bits, and a run of 30 s then goes its own way); each is tight enough that the regression
// it names trips it. Only what can fail in CI is bounded: coverage and accuracy. Speed is
// reported in the report (not at all from a sanitizer build), never asserted here.
//
// The run uses the world's idealised camera (gridgaze-eval --camera idealised): the bounds are
// regression bounds, derived on the camera whose errors are exactly the sensor model's, where a
// change in the mapping or the gaze shows as itself. The realistic camera (the world's default,
// issue 15) is what the report grades; its figures fall far short of several of these bounds
// today (false points the mapper cannot tell from obstacles: README "Evaluation"), which is a
// finding to report, not a regression to gate CI on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "eval/build_info.hpp"
#include "eval/evaluation.hpp"
#include "eval/thesis_values.hpp"

namespace {

const eval::Report& quickReport() {
  static const eval::Report report = [] {
    eval::EvaluationOptions o;
    o.out = EVAL_QUICK_OUT;
    o.quick = true;
    o.camera = world::CameraModelKind::Idealised;
    o.commandLine = "eval_quick_test (gridgaze-eval --quick --camera idealised)";
    return eval::evaluate(o);
  }();
  return report;
}

// The mean of a metric; fails the test when the report lacks it.
double value(const std::string& key) {
  const eval::Metric* m = quickReport().find(key);
  EXPECT_NE(m, nullptr) << key;
  if (m == nullptr || m->values.empty()) {
    ADD_FAILURE() << key << " has no values";
    return 0.0;
  }
  return m->summary().mean;
}

TEST(EvalQuick, WritesTheReportWithEveryMetricAndTarget) {
  const eval::Report& r = quickReport();
  const std::filesystem::path out = EVAL_QUICK_OUT;
  for (const char* file : {"report.md", "report.json", "figure-7.2-validity.png",
                           "figure-7.5-trajectories.png", "table-7.4-experiment-1.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
    EXPECT_GT(std::filesystem::file_size(out / file), 100U) << file;
  }
  // Figure 7.1 is a timing: drawn only by a build that times.
  EXPECT_EQ(std::filesystem::exists(out / "figure-7.1-runtime.png"), !eval::buildInfo().sanitized);
  std::ifstream in(out / "report.json");
  std::stringstream json;
  json << in.rdbuf();
  std::ifstream mdIn(out / "report.md");
  std::stringstream md;
  md << mdIn.rdbuf();
  EXPECT_GT(r.metrics().size(), 100U);
  for (const eval::Metric& m : r.metrics()) {
    EXPECT_FALSE(m.values.empty()) << m.key;
    EXPECT_FALSE(m.definition.empty()) << m.key;
    EXPECT_NE(json.str().find("\"" + m.key + "\""), std::string::npos) << m.key;
    EXPECT_NE(md.str().find("`" + m.key + "`"), std::string::npos) << m.key;  // defined there
  }
  // The OctoMap target is a timing: not read in a sanitizer build.
  EXPECT_EQ(r.targets().size(), eval::buildInfo().sanitized ? 14U : 15U);
  EXPECT_NE(json.str().find("\"targets\""), std::string::npos);
  // How it was measured: the seed set and the build, in both files.
  EXPECT_NE(json.str().find("\"seed_set\": \"report\""), std::string::npos);
  EXPECT_NE(json.str().find("\"build_type\": \"" + eval::buildInfo().buildType + "\""),
            std::string::npos);
  EXPECT_NE(md.str().find("of the **report** set"), std::string::npos);
  EXPECT_NE(md.str().find("with " + eval::buildInfo().compiler), std::string::npos);
}

// 7.2: the grid shows no phantom obstacles, and the experiment is one where it could: false
// percepts came in and the sector model, without a filter, shows them.
TEST(EvalQuick, Validity72NoPhantomsInTheGrid) {
  EXPECT_EQ(value("validity.grid.max_phantom_cells"), 0.0);
  EXPECT_GE(value("validity.objects_mapped"), 3.0);  // of 4; one of five seeds maps 3
  EXPECT_GT(value("validity.outliers_injected"), 20.0);
  EXPECT_GE(value("validity.sector.max_phantoms"), 1.0);
}

// 7.3: occupied-state σ about the truth (quick run: 34.2 / 53.9 / 34.2 mm; report seeds 1-5
// reach 49.9 / 77.1 / 55.5 mm) within a margin of that, within the camera model's bound, and below
// the sector model's where its representatives are off the pole (86 / 198 mm and more).
TEST(EvalQuick, Accuracy73OccupiedSigma) {
  EXPECT_LT(value("accuracy.exp1.occupied.sigma_truth_mm"), 65.0);
  EXPECT_LT(value("accuracy.exp2.occupied.sigma_truth_mm"), 95.0);
  EXPECT_LT(value("accuracy.exp3.occupied.sigma_truth_mm"), 75.0);
  // Far below the thesis' 192.55 mm of experiment 3 (its timestamp problem, 7.3).
  EXPECT_LT(value("accuracy.exp3.occupied.sigma_truth_mm"), eval::thesis::kTable75Occupied[2]);
  for (const char* k : {"1", "2", "3"}) {
    const std::string p = std::string("accuracy.exp") + k + ".";
    EXPECT_LT(value(p + "occupied.sigma_truth_mm"), value(p + "occupied.bound_mm")) << k;
    EXPECT_GT(value(p + "occupied.samples"), 40.0) << k;
  }
  EXPECT_LT(value("accuracy.exp1.occupied.sigma_truth_mm"),
            value("accuracy.exp1.sector.sigma_truth_mm") - 20.0);
  EXPECT_LT(value("accuracy.exp2.occupied.sigma_truth_mm"),
            value("accuracy.exp2.sector.sigma_truth_mm") - 50.0);
}

// 7.4, table 7.6 (quick run: active 91.9 / 74.7 / 99.3 %; report seeds 1-5: front 99.2-99.7 %):
// active gaze observes the front at least 95 % (the thesis' 99.64 is the report's target; this
// bound leaves a run's spread), better than the sweep and ball tracking, and sees more of the field
// than ball tracking.
TEST(EvalQuick, Coverage74Experiment1) {
  const double front = value("coverage.exp1.active.front_observed");
  EXPECT_GT(front, 95.0);
  EXPECT_GT(front, value("coverage.exp1.localization.front_observed") + 3.0);
  EXPECT_GT(front, value("coverage.exp1.ball_tracking.front_observed") + 8.0);
  EXPECT_GT(value("coverage.exp1.active.field_observed"),
            value("coverage.exp1.ball_tracking.field_observed") + 15.0);
  // max-beam-length 3.5 m (quick run: 62.9 -> 72.0 %; full run 64.1 -> 73.9 %).
  EXPECT_GT(value("coverage.exp1.active.field_observed"), 68.0);
  // Raised from 70 with target-dwell-time 0 (full run: 86.5 -> 90.7 %, every seed higher).
  EXPECT_GT(value("coverage.exp1.active.ball_validity"), 74.0);
  EXPECT_GT(value("coverage.exp1.ball_tracking.ball_validity"), 85.0);
}

// Table 7.7 (quick run: active 78.0 / 74.7 / 98.6 %, look at ball 99.9 / 39.4 / 41.1 %).
TEST(EvalQuick, Coverage74Experiment2) {
  EXPECT_GT(value("coverage.exp2.active.front_observed"), 97.0);
  EXPECT_GT(value("coverage.exp2.active.front_observed"),
            value("coverage.exp2.look_at_ball.front_observed") + 30.0);
  EXPECT_GT(value("coverage.exp2.active.field_observed"),
            value("coverage.exp2.look_at_ball.field_observed") + 20.0);
  // max-beam-length 3.5 m (quick run: 67.0 -> 76.3 %; full run 70.0 -> 78.1 %).
  EXPECT_GT(value("coverage.exp2.active.field_observed"), 72.0);
  // Raised from 65 with target-dwell-time 0 (full run: 78.4 -> 80.8 %, every seed higher).
  EXPECT_GT(value("coverage.exp2.active.ball_validity"), 67.0);
  EXPECT_GT(value("coverage.exp2.look_at_ball.ball_validity"), 95.0);
}

// 7.5 (quick run: staring 0.14 with FOVE, 0.35 without, the sweep 0.27; seeds 1-5: with FOVE
// 0.13-0.15, always below without).
TEST(EvalQuick, InhibitionOfReturn75) {
  EXPECT_LT(value("ior.fove.staring"), 0.33);
  EXPECT_LT(value("ior.fove.staring"), value("ior.no_fove.staring"));
  EXPECT_GT(value("ior.fove.pan_entropy"), value("ior.no_fove.pan_entropy"));
}

// Team (quick run: union 88.0 %, one robot 61.0 %, accuracy 96.6 %, 601 B/s per robot; report
// seeds 1-5: union 84.9-91.1 %, one robot 59.8-63.6 %): sharing
// lets every robot know much more of the field than it saw itself, without making its map
// wrong, within the bandwidth budget.
TEST(EvalQuick, TeamSharing) {
  EXPECT_GT(value("team.fused.min_field_observed"), value("team.solo.field_observed") + 15.0);
  // Raised from 60 with max-beam-length 3.5 m (quick run: union 75.7 -> 87.0 %).
  EXPECT_GT(value("team.union.field_observed"), 80.0);
  // The union cannot exceed the field within the robots' reach (a bound, not a tuning number).
  EXPECT_LE(value("team.union.field_observed"), value("team.union.reachable"));
  EXPECT_GT(value("team.fused.accuracy"), 90.0);
  EXPECT_GT(value("team.fused.accuracy"), value("team.solo.accuracy") - 3.0);
  EXPECT_GT(value("team.bytes_per_s"), 100.0);
  EXPECT_LT(value("team.bytes_per_s"), 1250.0);  // team-bandwidth-budget
}

// 7.1 and OctoMap: the section is there; a sanitizer build says it did not time and records no
// time, any other build records its times (their values are reported, never bounded).
TEST(EvalQuick, RuntimeSectionExistsAndIsUntimedUnderSanitizers) {
  std::ifstream mdIn(std::filesystem::path(EVAL_QUICK_OUT) / "report.md");
  std::stringstream md;
  md << mdIn.rdbuf();
  const std::string text = md.str();
  const std::size_t section = text.find("## 7.1 Runtime");
  ASSERT_NE(section, std::string::npos);
  const std::size_t next = text.find("## 7.2", section);
  const std::string runtime = text.substr(section, next - section);
  const bool untimed = runtime.find(eval::kNotTimed) != std::string::npos;
  EXPECT_EQ(untimed, eval::buildInfo().sanitized);
  const eval::Report& r = quickReport();
  EXPECT_EQ(r.find("runtime.lut.total.mean_ms") != nullptr, !eval::buildInfo().sanitized);
  EXPECT_EQ(r.find("octomap.ratio") != nullptr, !eval::buildInfo().sanitized);
}

}  // namespace
