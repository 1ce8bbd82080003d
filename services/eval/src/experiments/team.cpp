#include <algorithm>
#include <string>

#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/team_experiment.hpp"
#include "gaze/gaze_parameters.hpp"
#include "grid/mapping_parameters.hpp"

namespace eval {

namespace {

void defineTeamMetrics(Report& report) {
  defineMetrics(
      report, "team.",
      {{"solo.field_observed", "%",
        "Mean over the team's robots and the 500 ms samples of the share of field cells the "
        "robot's own ObstacleGridMap has observed (one robot alone)."},
       {"solo.accuracy", "%",
        "Share of the known field cells of the own ObstacleGridMap that agree with the truth "
        "(occupied within 0.1 m of an obstacle, free touching none), mean over robots and "
        "samples."},
       {"union.field_observed", "%",
        "Mean over the 500 ms samples of the share of field cells at least one of the three "
        "robots has observed in its own ObstacleGridMap (5 cm): the team's field observed, at "
        "the resolution it was observed in."},
       {"fused.field_observed", "%",
        "Mean over robots and samples of the share of field cells the robot's fused "
        "OccupancyGridMap (own map with the teammates' shares) knows; a received share cell "
        "(20 cm) counts all its 5 cm cells, so this is not area observed (see "
        "team.union.field_observed)."},
       {"fused.teammate_blocks_field_observed", "%",
        "Mean over robots and samples of the share of the field's share cells "
        "(share-downsampling-factor × 5 cm, 20 cm) in which the robot's own ObstacleGridMap "
        "observed no cell and its fused OccupancyGridMap knows one: the teammates' contribution "
        "counted at the resolution they sent it in."},
       {"fused.unobserved_known_percent", "%",
        "Mean over robots and samples of the share of the field cells the fused map knows that "
        "no robot of the team has observed in its own 5 cm map: what counting a received share "
        "cell as all its cells adds to team.fused.field_observed."},
       {"fused.min_field_observed", "%",
        "The lowest per-robot mean of the fused map's known share of the field."},
       {"fused.accuracy", "%",
        "Share of the known field cells of the fused OccupancyGridMap that agree with the "
        "truth, mean over robots and samples."},
       {"min_ball_validity", "%",
        "The lowest per-robot mean validity of the robot's own ball model."},
       {"min_ball_known_with_team", "%",
        "The lowest per-robot share of samples in which the ball the robot's gaze was given (its "
        "own, or the team ball where its own was invalid) had at least ball-lost-validity."},
       {"min_front_observed", "%",
        "The lowest per-robot mean share of the robot's front (1 m, ±60°) its own map has "
        "observed."},
       {"union.reachable", "%",
        "Mean over the 500 ms samples of the share of field cells within max(max-beam-length, "
        "max-obstacle-distance) of at least one team robot's true position: the most "
        "team.union.field_observed could be."},
       {"bytes_per_s", "B/s",
        "Mean over the robots of the share bytes each sent per second (XCDR1 wire size)."}});
}

// Defines (on the first seed) and records team.robotN.*.
void recordTeamRobot(Report& report, const TeamRobotResult& r) {
  const std::string n = std::to_string(r.id);
  const std::string p = "team.robot" + n + ".";
  defineMetrics(
      report, p,
      {{"ball_validity", "%", "Mean validity of team robot " + n + "'s own ball model."},
       {"ball_validity_with_team", "%",
        "Mean validity of the ball team robot " + n +
            "'s gaze was given: its own, or the team ball (teammates' balls fused) where its own "
            "was invalid."},
       {"ball_known", "%",
        "Share of samples in which team robot " + n +
            "'s own ball model had at least the gaze's ball-lost-validity."},
       {"ball_known_with_team", "%",
        "Share of samples in which the ball team robot " + n +
            "'s gaze was given (own or team) had at least ball-lost-validity."},
       {"team_ball_share", "%",
        "Share of samples in which team robot " + n + "'s gaze was given the team ball."},
       {"ball_error", "m",
        "Mean distance from the true ball of the ball team robot " + n +
            "'s gaze was given, over the samples in which it was known."},
       {"front_observed", "%",
        "Mean share of team robot " + n + "'s front its own map has observed."},
       {"fused_field_observed", "%",
        "Mean share of the field team robot " + n + "'s fused map knows."},
       {"ball_in_reach", "%",
        "Share of samples in which the true ball lay within team robot " + n +
            "'s camera reach (nearer than the camera's maximum distance, bearing within the pan "
            "limit plus half the opening angle; occlusion not counted)."},
       {"ball_distance", "m", "Mean distance from team robot " + n + " to the ball."}});
  recordMetrics(report, p,
                {{"ball_validity", 100.0 * r.own.ballValidity},
                 {"ball_validity_with_team", 100.0 * r.ballValidityWithTeam},
                 {"ball_known", 100.0 * r.ballKnown},
                 {"ball_known_with_team", 100.0 * r.ballKnownWithTeam},
                 {"team_ball_share", 100.0 * r.teamBallShare},
                 {"ball_error", r.ballError},
                 {"ball_in_reach", 100.0 * r.ballInReach},
                 {"ball_distance", r.ballDistance},
                 {"front_observed", 100.0 * r.own.frontObserved},
                 {"fused_field_observed", 100.0 * r.fusedObserved}});
}

// Opponent tracks against the truth (issue 16): team.robotN.opponent_* and team.opponents.*.
void recordOpponents(Report& report, const TeamResult& t) {
  OpponentScore pooled;
  for (const TeamRobotResult& r : t.robots) {
    const std::string n = std::to_string(r.id);
    const std::string p = "team.robot" + n + ".";
    defineMetrics(
        report, p,
        {{"opponent_precision", "%",
          "Share of team robot " + n +
              "'s confirmed opponent tracks (500 ms samples) within 0.3 m of an "
              "opponent, paired one to one, nearest first."},
         {"opponent_recall", "%",
          "Share of the opponents on the field (all of them, in every sample) that "
          "have one of team robot " +
              n + "'s confirmed tracks within 0.3 m."},
         {"opponent_error", "m",
          "Mean distance between team robot " + n + "'s matched tracks and their opponents."}});
    recordMetrics(report, p,
                  {{"opponent_precision", 100.0 * r.opponents.precision()},
                   {"opponent_recall", 100.0 * r.opponents.recall()},
                   {"opponent_error", r.opponents.meanError()}});
    pooled += r.opponents;
  }
  defineMetrics(report, "team.opponents.",
                {{"precision", "%", "Opponent track precision pooled over the team's robots."},
                 {"recall", "%", "Opponent recall pooled over the team's robots."},
                 {"error", "m", "Mean position error of the matched tracks, all robots."},
                 {"tracks", "tracks", "Mean number of confirmed tracks per robot and sample."}});
  const double perRobotSample =
      t.samples > 0 && !t.robots.empty() ? static_cast<double>(t.samples * t.robots.size()) : 1.0;
  recordMetrics(report, "team.opponents.",
                {{"precision", 100.0 * pooled.precision()},
                 {"recall", 100.0 * pooled.recall()},
                 {"error", pooled.meanError()},
                 {"tracks", pooled.tracks / perRobotSample}});
}

// Mean over the team's robots of `of`, summed robot by robot as of(r) / robots.
template <class Of>
double meanOverRobots(const TeamResult& t, Of of) {
  double mean = 0.0;
  for (const TeamRobotResult& r : t.robots) {
    mean += of(r) / static_cast<double>(t.robots.size());
  }
  return mean;
}

// The least over the team's robots of `of` (a share: 1 without robots).
template <class Of>
double minOverRobots(const TeamResult& t, Of of) {
  double least = 1.0;
  for (const TeamRobotResult& r : t.robots) {
    least = std::min(least, of(r));
  }
  return least;
}

// The A/B of issue 16: the same seeds with each robot's gaze ignoring its teammates' evidence
// (team-gaze-weight 0; they still share and fuse maps, and their poses stay gaze objects).
void defineSoloGazeMetrics(Report& report) {
  defineMetrics(report, "team.solo_gaze.",
                {{"union.field_observed", "%",
                  "team.union.field_observed with solo gaze (each robot's gaze ignoring the "
                  "teammates' evidence), same seeds."},
                 {"min_ball_validity", "%", "team.min_ball_validity with solo gaze."},
                 {"min_front_observed", "%", "team.min_front_observed with solo gaze."}});
}

void recordSoloGazeRobot(Report& report, const TeamRobotResult& r) {
  const std::string n = std::to_string(r.id);
  const std::string p = "team.solo_gaze.robot" + n + ".";
  defineMetrics(report, p,
                {{"ball_validity", "%", "Mean ball validity of team robot " + n + ", solo gaze."},
                 {"front_observed", "%",
                  "Mean share of team robot " + n +
                      "'s front its own map has observed, solo "
                      "gaze."}});
  recordMetrics(report, p,
                {{"ball_validity", 100.0 * r.own.ballValidity},
                 {"front_observed", 100.0 * r.own.frontObserved}});
}

}  // namespace

void runTeamExperiment(const ExperimentContext& context, const world::Scenario& team,
                       const std::vector<std::uint64_t>& seeds, double duration) {
  defineTeamMetrics(context.report);
  defineAuditMetrics(context.report, "team.",
                     "pooled over the team's robots, each against its fused OccupancyGridMap "
                     "(teammates drawn from their shared poses), team.yaml");
  for (const std::uint64_t seed : seeds) {
    TeamOptions o;
    o.duration = duration;
    o.seed = seed;
    const TeamResult t = runTeam(team, o);
    for (const TeamRobotResult& r : t.robots) {
      recordTeamRobot(context.report, r);
    }
    recordOpponents(context.report, t);
    using R = const TeamRobotResult&;
    const double soloField = meanOverRobots(t, [](R r) { return r.own.fieldObserved; });
    const double fusedField = meanOverRobots(t, [](R r) { return r.fusedObserved; });
    const double bytes = meanOverRobots(t, [](R r) { return r.bytesPerSecond; });
    recordMetrics(
        context.report, "team.",
        {{"solo.field_observed", 100.0 * soloField},
         {"solo.accuracy", 100.0 * meanOverRobots(t, [](R r) { return r.ownAccuracy; })},
         {"union.field_observed", 100.0 * t.unionObserved},
         {"union.reachable", 100.0 * t.unionReachable},
         {"fused.field_observed", 100.0 * fusedField},
         {"fused.min_field_observed",
          100.0 * minOverRobots(t, [](R r) { return r.fusedObserved; })},
         {"fused.accuracy", 100.0 * meanOverRobots(t, [](R r) { return r.fusedAccuracy; })},
         {"min_ball_validity", 100.0 * minOverRobots(t, [](R r) { return r.own.ballValidity; })},
         {"min_ball_known_with_team",
          100.0 * minOverRobots(t, [](R r) { return r.ballKnownWithTeam; })},
         {"min_front_observed", 100.0 * minOverRobots(t, [](R r) { return r.own.frontObserved; })},
         {"bytes_per_s", bytes},
         {"fused.teammate_blocks_field_observed",
          100.0 * meanOverRobots(t, [](R r) { return r.teammateBlocks; })},
         {"fused.unobserved_known_percent",
          100.0 * meanOverRobots(t, [](R r) { return r.fusedUnobserved; })}});
    MissedSummary missed;
    FilterAudit filters;
    for (const TeamRobotResult& r : t.robots) {
      missed += r.missed;
      filters += r.filters;
    }
    recordAuditMetrics(context.report, "team.", missed, filters);
    context.progress.done("team of three, seed " + std::to_string(seed) + ": union " +
                          format(100.0 * t.unionObserved, 1) + " % of the field, fused " +
                          format(100.0 * fusedField, 1) + " %, alone " +
                          format(100.0 * soloField, 1) + " %, " + format(bytes, 0) +
                          " B/s per robot");
  }
  defineSoloGazeMetrics(context.report);
  for (const std::uint64_t seed : seeds) {
    TeamOptions o;
    o.duration = duration;
    o.seed = seed;
    o.teamAware = false;
    const TeamResult t = runTeam(team, o);
    for (const TeamRobotResult& r : t.robots) {
      recordSoloGazeRobot(context.report, r);
    }
    using R = const TeamRobotResult&;
    recordMetrics(
        context.report, "team.solo_gaze.",
        {{"union.field_observed", 100.0 * t.unionObserved},
         {"min_ball_validity", 100.0 * minOverRobots(t, [](R r) { return r.own.ballValidity; })},
         {"min_front_observed",
          100.0 * minOverRobots(t, [](R r) { return r.own.frontObserved; })}});
    context.progress.done("team of three, solo gaze, seed " + std::to_string(seed) + ": union " +
                          format(100.0 * t.unionObserved, 1) + " % of the field");
  }
}

namespace {

void writeRobotTable(std::ostream& md, const Report& report) {
  static const char* const kRoles[] = {"goalie", "striker", "defender (random walk)"};
  tableHeader(md, {"robot", "role", "ball validity (own) [%]", "ball validity (own or team) [%]",
                   "ball known (own / own or team) [%]", "team ball used [%]",
                   "ball error (own or team) [m]", "ball in reach [%]", "distance to ball [m]",
                   "front observed [%]", "fused field [%]"});
  for (int id = 1; id <= 3; ++id) {
    const std::string p = "team.robot" + std::to_string(id) + ".";
    if (report.find(p + "ball_validity") != nullptr) {
      tableRow(
          md,
          {std::to_string(id), kRoles[id - 1], cell(report, p + "ball_validity", 1),
           cell(report, p + "ball_validity_with_team", 1),
           cell(report, p + "ball_known", 1) + " / " + cell(report, p + "ball_known_with_team", 1),
           cell(report, p + "team_ball_share", 1), cell(report, p + "ball_error", 2),
           cell(report, p + "ball_in_reach", 1), cell(report, p + "ball_distance", 2),
           cell(report, p + "front_observed", 1), cell(report, p + "fused_field_observed", 1)});
    }
  }
}

// Opponent tracking (8.1) against the truth.
void writeOpponentSection(std::ostream& md, const Report& report) {
  md << "\n### Opponents\n\n"
     << "Each robot tracks opponents (team::OpponentTracker) in its ObstacleGridMap with its "
        "teammates' shares drawn into a scratch copy: clusters no static object or the robot "
        "itself explains and no teammate's fresh shared pose claims (Mahalanobis gate, pose σ "
        "grown with its age), associated by global nearest neighbour in a χ² gate with noise "
        "growing with distance, confirmed after 3 hits in 5 tracking frames, deleted after 2 "
        "misses in view or 2 s out of view. A confirmed track, predicted to the sample, counts "
        "when it lies within 0.3 m of one of the three opponents (one to one); recall counts all "
        "three, wherever they are.\n\n";
  tableHeader(md, {"robot", "precision [%]", "recall [%]", "mean error [m]"});
  for (int id = 1; id <= 3; ++id) {
    const std::string p = "team.robot" + std::to_string(id) + ".";
    if (report.find(p + "opponent_precision") != nullptr) {
      tableRow(md, {std::to_string(id), cell(report, p + "opponent_precision", 1),
                    cell(report, p + "opponent_recall", 1), cell(report, p + "opponent_error", 2)});
    }
  }
  if (report.find("team.opponents.precision") != nullptr) {
    tableRow(md,
             {"team", cell(report, "team.opponents.precision", 1),
              cell(report, "team.opponents.recall", 1), cell(report, "team.opponents.error", 2)});
    md << "\nConfirmed tracks per robot and sample: " << cell(report, "team.opponents.tracks", 2)
       << ".\n";
  }
}

// Team-aware against solo gaze, same seeds (issue 16's A/B).
void writeSoloGazeTable(std::ostream& md, const Report& report) {
  if (report.find("team.solo_gaze.union.field_observed") == nullptr) {
    return;
  }
  md << "\nA/B, same seeds: team-aware gaze (the cell entropy is that of the cell fused with the "
        "teammates' evidence, own evidence alone within team-gaze-own-radius) against solo gaze "
        "(team-gaze-weight 0: each robot's gaze ignores the teammates' evidence). Goal: union "
        "+5 points, no robot's front or ball validity down by more than 1 point.\n\n";
  tableHeader(md, {"measure", "team-aware gaze", "solo gaze", "difference [points]"});
  const auto row = [&](const std::string& label, const std::string& aware,
                       const std::string& solo) {
    tableRow(md, {label, cell(report, aware, 1), cell(report, solo, 1),
                  format(report.mean(aware) - report.mean(solo), 1)});
  };
  row("union field observed [%]", "team.union.field_observed",
      "team.solo_gaze.union.field_observed");
  for (int id = 1; id <= 3; ++id) {
    const std::string n = std::to_string(id);
    if (report.find("team.solo_gaze.robot" + n + ".front_observed") == nullptr) {
      continue;
    }
    row("robot " + n + " front observed [%]", "team.robot" + n + ".front_observed",
        "team.solo_gaze.robot" + n + ".front_observed");
    row("robot " + n + " ball validity [%]", "team.robot" + n + ".ball_validity",
        "team.solo_gaze.robot" + n + ".ball_validity");
  }
  md << "\nThe union cannot rise above the reach bound (" << cell(report, "team.union.reachable", 1)
     << " %), which solo gaze already nearly fills.\n";
}

}  // namespace

void writeTeamSection(std::ostream& md, const Report& report) {
  const grid::MappingParameters mapping{};
  md << "## Team: one robot against three sharing maps\n\n"
     << "team.yaml: goalie, striker and defender of team 1 against three scripted opponents, each "
        "with active gaze, sharing its ObstacleGridMap at the rate its 1250 B/s budget allows "
        "and fusing the others' (8.1), in one process without DDS, as the services run it: "
        "teammates' poses become teammate objects of the gaze's DynamicMapObjectList, and their "
        "grids, summed in log-odds at share-evidence-fraction 0.5, the team evidence that the "
        "gaze fuses with each cell's own (team-gaze-weight 1, own evidence alone within 1 m of "
        "the robot; recomputed with each share and every 100 ms).\n\n";
  md << "The field observed is counted at the resolution it was observed in: the headline is "
        "the union of the robots' own observations at 5 cm; the teammates' contribution to a "
        "robot's fused map is counted in the 20 cm share cells it came in. The fused map's known "
        "share counts a received 20 cm cell as all its sixteen 5 cm cells; the part of it no "
        "robot observed is given beside it.\n\n";
  tableHeader(md, {"measure", "one robot (own map)", "team"});
  tableRow(md, {"**team field observed** (union of own maps, 5 cm) [%]",
                cell(report, "team.solo.field_observed", 1),
                cell(report, "team.union.field_observed", 1)});
  tableRow(md, {"teammates' contribution, in share cells (20 cm) [% of the field's]", "–",
                cell(report, "team.fused.teammate_blocks_field_observed", 1)});
  tableRow(md, {"fused map knows (a 20 cm share cell = 16 cells) [%]", "–",
                cell(report, "team.fused.field_observed", 1)});
  tableRow(md, {"of the fused map's known cells, observed by no robot [%]", "–",
                cell(report, "team.fused.unobserved_known_percent", 1)});
  tableRow(md, {"accuracy of known field cells [%]", cell(report, "team.solo.accuracy", 1),
                cell(report, "team.fused.accuracy", 1)});
  tableRow(md, {"missed obstacles in the fused map [% of samples] / objects", "–",
                cell(report, "team.missed_obstacles.sample_percent", 1) + " / " +
                    cell(report, "team.missed_obstacles.objects", 1)});
  tableRow(md, {"bytes sent per robot [B/s]", "0", cell(report, "team.bytes_per_s", 0)});
  md << "\nThe field cells within reach of some robot (max-beam-length "
     << format(mapping.maxBeamLength, 1) << " m, max-obstacle-distance "
     << format(mapping.maxObstacleDistance, 1)
     << " m) bound the union: " << cell(report, "team.union.reachable", 1)
     << " %. Team 1 keeps to its own half (goalie, defender's region x ≤ −0.3 m), so the far "
        "corners of the opponents' half lie beyond every robot's reach: where the reach stays "
        "below 95 % of the field, so does the union.\n\n";
  writeRobotTable(md, report);
  md << "\nThe own ball's validity can only be as high as the ball is within a robot's reach: "
        "the goalie stays in its goal, about 3 m from a ball played around the centre, and the "
        "defender walks at random with the ball behind or beyond 4.5 m for much of the time. "
        "Each share carries its sender's own ball (36 octets); each robot fuses its teammates' "
        "balls (team::TeamBall: predicted to the frame, covariance inflated by age and the "
        "sender's localization reliability, χ² gate at team-ball-gate-probability, Kalman "
        "update) and its gaze is given that team ball where its own validity is below "
        "team-ball-own-min-validity and the team ball's is higher. \"Known\": validity at least "
        "the gaze's ball-lost-validity ("
     << format(gaze::GazeParameters{}.ballLostValidity, 1) << ").\n";
  writeSoloGazeTable(md, report);
  writeOpponentSection(md, report);
}

}  // namespace eval
