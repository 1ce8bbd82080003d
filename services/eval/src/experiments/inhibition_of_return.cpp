#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <string>

#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/plot.hpp"
#include "grid/map_rendering.hpp"

namespace eval {

namespace {

constexpr const char* kSweepPanel = "(a) fixed trajectory (look_around)";

std::string panelOf(bool fove) {
  return fove ? "(c) active gaze with FOVE" : "(b) active gaze without FOVE";
}

// One panel of figure 7.5: pan against tilt (up is up for the camera), in degrees.
cv::Mat trajectoryPanel(const std::string& name, const Trajectory& path) {
  Series s{name, {}, {}, cv::Scalar(180, 60, 0)};
  for (std::size_t k = 0; k < path.pan.size(); ++k) {
    s.x.push_back(path.pan[k] * 180.0 / std::numbers::pi);
    s.y.push_back(-path.tilt[k] * 180.0 / std::numbers::pi);
  }
  PlotOptions po;
  po.title = name;
  po.xLabel = "pan [deg]";
  po.yLabel = "-tilt";
  po.width = 480;
  po.height = 360;
  po.xMin = -115.0;
  po.xMax = 115.0;
  po.yMin = -60.0;
  po.yMax = 10.0;
  const Series one[] = {s};
  return linePlot(one, po);
}

// Figure 7.5: the panels side by side, in the order of their names (a), (b), (c).
void writeFigure75(const std::map<std::string, Trajectory>& paths,
                   const std::filesystem::path& file) {
  std::vector<cv::Mat> panels;
  for (const auto& [name, path] : paths) {
    panels.push_back(trajectoryPanel(name, path));
  }
  if (!panels.empty()) {
    cv::Mat figure;
    cv::hconcat(panels, figure);
    grid::writeImage(figure, file.string());
  }
}

}  // namespace

void runInhibitionOfReturnExperiment(const ExperimentContext& context, const world::Scenario& exp1,
                                     const std::vector<std::uint64_t>& seeds, double duration,
                                     const std::optional<Trajectory>& sweep) {
  defineCoverageMetrics(context.report, "ior.fove.",
                        "active gaze with FOVE and without inhibition marks (7.5 c)", nullptr);
  defineCoverageMetrics(context.report, "ior.no_fove.",
                        "active gaze without FOVE and without inhibition marks (7.5 b)", nullptr);
  std::map<std::string, Trajectory> paths;
  if (sweep) {
    paths[kSweepPanel] = *sweep;
  }
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (const bool fove : {false, true}) {
      RunOptions o;
      o.duration = duration;
      o.seed = seeds[i];
      o.parameters.inhibitionOfReturn = false;  // as in 7.5: FOVE alone
      o.parameters.useFove = fove;
      const RunResult r = runScenario(exp1, o);
      recordCoverageMetrics(context.report, fove ? "ior.fove." : "ior.no_fove.", r);
      if (i == 0) {
        paths[panelOf(fove)] = Trajectory{r.pan, r.tilt};
      }
      context.progress.done("7.5 active gaze " + std::string(fove ? "with" : "without") +
                            " FOVE, seed " + std::to_string(seeds[i]) + ": staring " +
                            format(staringShare(r.pan), 2));
    }
  }
  writeFigure75(paths, context.out / "figure-7.5-trajectories.png");
}

void writeInhibitionOfReturnSection(std::ostream& md, const Report& report) {
  md << "## 7.5 Inhibition of return (figure 7.5)\n\n"
     << "Experiment 1's set-up. Staring: the largest share of frames whose head pan lies within "
        "one 20° window; pan entropy: bits of the pan histogram in 10° bins.\n\n";
  tableHeader(md, {"head control", "staring", "pan entropy [bit]", "ball validity [%]",
                   "field observed [%]"});
  const std::pair<std::string, const char*> rows[] = {
      {kSweepPanel, "coverage.exp1.localization."},
      {panelOf(false), "ior.no_fove."},
      {panelOf(true), "ior.fove."},
      {"active gaze with FOVE and inhibition marks (our default)", "coverage.exp1.active."}};
  for (const auto& [name, prefix] : rows) {
    const std::string p = prefix;
    tableRow(md, {name, cell(report, p + "staring", 2), cell(report, p + "pan_entropy", 2),
                  cell(report, p + "ball_validity", 1), cell(report, p + "field_observed", 1)});
  }
  md << "\n![figure 7.5](figure-7.5-trajectories.png)\n\n";
}

}  // namespace eval
