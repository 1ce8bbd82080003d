// The experiments of gridgaze-eval (issue 8), one run function and one report.md section each,
// in the order evaluate() runs them and report.md tells them: thesis chapter 7 (7.1 runtime,
// 7.2 validity, 7.3 accuracy, 7.4 observation coverage, 7.5 inhibition of return), OctoMap
// beside our beam updates, the team against one robot (8.1), and the targets read against their
// metrics. A run function declares its metrics, runs, records into the report and draws its
// figure; the section writer reads the report. Sources: src/experiments/<experiment>.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/map_audit.hpp"
#include "eval/octomap_comparison.hpp"
#include "eval/report.hpp"
#include "world/scenario.hpp"

namespace eval {

// --- What every experiment shares (context.cpp) --------------------------------------------

// How long each experiment runs (s). Full runs take the thesis' 60 s where it names a duration
// (7.4); 7.2 and 7.3 name none. Quick runs (CI) shorten 7.1, 7.4/7.5 and the team.
struct Durations {
  double runtime;
  double validity;
  double accuracy;
  double coverage;  // 7.4 and 7.5
  double team;
};

Durations durationsFor(bool quick);

// Progress: one line per run with its number, the elapsed time and what it was.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  Progress(std::ostream* out, int total);  // out null: silent
  void done(const std::string& what);
  double elapsed() const;  // s since construction

 private:
  std::ostream* out_;
  int total_;
  int count_ = 0;
  Clock::time_point start_;
};

// The report an experiment records into, its progress and where its figures go.
struct ExperimentContext {
  Report& report;
  Progress& progress;
  const std::filesystem::path& out;
};

// --- 7.1 runtime, tables 7.3 and 7.1, figure 7.1 (runtime.cpp) -----------------------------

// Per seed, one timed run of the goalie of `team` with the entropy look-up table and one with
// the exact log2; records runtime.* (each component's time per frame), draws
// figure-7.1-runtime.png from the first seed. Returns each seed's percept rays of its run with
// the look-up table, which the OctoMap comparison inserts again.
std::vector<std::vector<RayFrame>> runRuntimeExperiment(const ExperimentContext& context,
                                                        const world::Scenario& team,
                                                        const std::vector<std::uint64_t>& seeds,
                                                        double duration);

// "7.1 Runtime": table 7.3 (per component), table 7.1 (with and without the look-up table) and
// figure 7.1; untimed (a sanitizer build, build_info.hpp), only that it was not timed.
void writeRuntimeSection(std::ostream& md, const Report& report, bool timed);

// --- OctoMap beside our beam updates, a peer beyond chapter 7 (octomap.cpp) -----------------

// Per seed, compareWithOctomap on that seed's rays (`rays[i]` of `seeds[i]`, as
// runRuntimeExperiment returns them) on `team`'s carpet at the default resolution; records
// octomap.* (rays per second of both, their ratio).
void runOctomapExperiment(const ExperimentContext& context, const world::Scenario& team,
                          const std::vector<std::uint64_t>& seeds,
                          const std::vector<std::vector<RayFrame>>& rays);

// "OctoMap beside our beam updates": the rays per second of both and their ratio; untimed, only
// that it was not timed.
void writeOctomapSection(std::ostream& md, const Report& report, bool timed);

// --- 7.2 validity, figure 7.2 (validity.cpp) -----------------------------------------------

// runValidity on `figure72` (three poles and a box, fast head sweeps, false percepts) once per
// seed; records validity.* (phantoms of the sector model and of the grid), draws
// figure-7.2-validity.png from the first seed.
void runValidityExperiment(const ExperimentContext& context, const world::Scenario& figure72,
                           const std::vector<std::uint64_t>& seeds, double duration);

// "7.2 Validity": the phantoms of both models beside the thesis', figure 7.2.
void writeValiditySection(std::ostream& md, const Report& report);

// --- 7.3 accuracy, tables 7.4 and 7.5 (accuracy.cpp) ---------------------------------------

// runAccuracy on each of table 7.4's pole placements (`table74[k]` is experiment k + 1) for each
// of `seeds`; records accuracy.expN.* (σ of the sector model's, occupied and free cells' errors,
// the smear, the filters' false rejections), draws table-7.4-experiment-N.png from each
// experiment's first seed.
void runAccuracyExperiment(const ExperimentContext& context,
                           const std::vector<world::Scenario>& table74,
                           const std::vector<std::uint64_t>& seeds, double duration);

// "7.3 Accuracy": table 7.5's σ per experiment and state beside the thesis'.
void writeAccuracySection(std::ostream& md, const Report& report);

// --- 7.4 observation coverage, tables 7.6 and 7.7 (coverage.cpp) ----------------------------

// The head's path over a run (rad, every frame), for figure 7.5.
struct Trajectory {
  std::vector<double> pan;
  std::vector<double> tilt;
};

// The measures of one coverage run under `prefix`, shared by 7.4 and 7.5: ball_validity,
// field_observed, front_observed (with the thesis' three values when it has them), staring
// and pan_entropy.
void defineCoverageMetrics(Report& report, const std::string& prefix, const std::string& what,
                           const double* thesisValues);
void recordCoverageMetrics(Report& report, const std::string& prefix, const RunResult& run);

// Experiment 1 (robot standing: active gaze, the look_around sweep, ball tracking) on each of
// `exp1Seeds` and experiment 2 (robot walking around the ball: active gaze, look at ball, the
// sweep) on each of `exp2Seeds`; records coverage.exp1.* and coverage.exp2.*. Returns the
// sweep's head path of experiment 1's first seed (figure 7.5 a), none without seeds.
std::optional<Trajectory> runCoverageExperiment(const ExperimentContext& context,
                                                const world::Scenario& exp1,
                                                const std::vector<std::uint64_t>& exp1Seeds,
                                                const world::Scenario& exp2,
                                                const std::vector<std::uint64_t>& exp2Seeds,
                                                double duration);

// "7.4 Observation coverage": tables 7.6 and 7.7 beside the thesis'.
void writeCoverageSection(std::ostream& md, const Report& report, double duration);

// --- 7.5 inhibition of return, figure 7.5 (inhibition_of_return.cpp) ------------------------

// Active gaze without inhibition marks, without and with FOVE, on experiment 1 (`exp1`) for
// each of `seeds`; records ior.no_fove.* and ior.fove.* (how long the head stares), draws
// figure-7.5-trajectories.png from the first seed's head paths beside `sweep` (panel a).
void runInhibitionOfReturnExperiment(const ExperimentContext& context, const world::Scenario& exp1,
                                     const std::vector<std::uint64_t>& seeds, double duration,
                                     const std::optional<Trajectory>& sweep);

// "7.5 Inhibition of return": staring and pan entropy of the four head controls, figure 7.5.
void writeInhibitionOfReturnSection(std::ostream& md, const Report& report);

// --- The team against one robot, 8.1 beyond chapter 7 (team.cpp) ---------------------------

// runTeam on `team` (three robots of team 1 sharing their maps) once per seed; records team.*
// (one robot's own map against the fused and the union coverage, accuracy, the weakest robot's
// ball validity and front, bytes sent) and team.robotN.* per robot.
void runTeamExperiment(const ExperimentContext& context, const world::Scenario& team,
                       const std::vector<std::uint64_t>& seeds, double duration);

// "Team: one robot against three sharing maps": the team table and one row per robot.
void writeTeamSection(std::ostream& md, const Report& report);

// --- Stricter measures shared by the experiments (audit.cpp, map_audit.hpp) ----------------

// Under `prefix`: missed_obstacles.* (MissedObstacles) and filters.* (FilterAudit), `what` says
// of which run.
void defineAuditMetrics(Report& report, const std::string& prefix, const std::string& what);
void recordAuditMetrics(Report& report, const std::string& prefix, const MissedSummary& missed,
                        const FilterAudit& filters);
// Under `prefix`: filters.* only (runs without a missed-obstacle count).
void defineFilterMetrics(Report& report, const std::string& prefix, const std::string& what);
void recordFilterMetrics(Report& report, const std::string& prefix, const FilterAudit& filters);

// "Filters the thesis does not describe": the false rejections of min-occupied-count and of the
// line-of-sight check per experiment, the thesis' outlier filter beside them.
void writeFilterSection(std::ostream& md, const Report& report);

// --- The targets (targets.cpp) -----------------------------------------------------

// Reads every target against the metrics of the experiments above (run them first): no
// phantoms (7.2), σ (7.3), coverage (7.4), the team's and, when `timed`, OctoMap's; keeps them in
// the report.
void addTargets(Report& report, bool timed);

// "Targets": each target, our value, its bound, met or not, and how many are missed.
void writeTargetsSection(std::ostream& md, const Report& report);

// "Where we fall short": every target missed, with our value and the bound.
void writeShortfallSection(std::ostream& md, const Report& report);

}  // namespace eval
