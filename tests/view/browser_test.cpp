// gridgaze-view in a real browser (issue 18 item 3): a team of two robots (world, mappers, gazes
// on loopback, domain 114) and gridgaze-view; headless Chromium loads the page, dumps its DOM and
// takes a screenshot (kept in the build tree, path printed). Checks: each robot's two map canvases
// are drawn (not blank, field-line pixels along the field's lines and not between them, the
// robot's pose drawn), and the services' numbers the page shows match their status read over DDS
// at the same time: the cycle count the page shows for a mapper is one of the statuses the test
// received meanwhile, and its rate is within 10 % of the rate that status and the one before it
// give. Skipped when Chromium is not installed. Also checks item 2 over DDS: each gaze publishes
// its entropy map (GRID_ENTROPY, UINT8-zstd, with the 1 bit of unknown cells).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "dds/convert.hpp"
#include "dds/entropy_map.hpp"
#include "dds/waitset.hpp"
#include "grid/field_geometry.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 114;
constexpr int kRobots = 2;
const fs::path kArtefacts = GRIDGAZE_VIEW_ARTEFACTS;

std::optional<fs::path> findChromium() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path candidate = fs::path(dir) / name;
      if (fs::exists(candidate)) {
        return candidate;
      }
    }
  }
  return std::nullopt;
}

// Runs `command` (a shell line), returning its stdout.
std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    out.append(buffer, n);
  }
  pclose(pipe);
  return out;
}

std::string chromium(const fs::path& binary, const std::string& mode, const std::string& url) {
  // The window is tall enough for two robots' maps, the legend and the services' table; scale 1
  // so that a CSS pixel is a screenshot pixel. A profile of its own: a second Chromium on the
  // default profile (another test, a person) would take the run over and exit at once.
  const fs::path profile = kArtefacts / ("chromium-profile-" + std::to_string(getpid()));
  const std::string out = run("timeout 45 " + binary.string() +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars"
                              " --window-size=1280,1300 --force-device-scale-factor=1"
                              " --user-data-dir=" +
                              profile.string() + " " + mode + " '" + url + "' 2>>" +
                              (kArtefacts / "chromium.log").string());
  std::error_code ec;
  fs::remove_all(profile, ec);
  return out;
}

// The element `id="<id>"`'s opening tag in `dom`, and where the tag ends (std::regex is not used:
// GCC 12 warns about its own <regex> under the sanitizer flags, and warnings are errors).
std::optional<std::pair<std::string, std::size_t>> openingTag(const std::string& dom,
                                                              const std::string& id) {
  const std::size_t at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) {
    return std::nullopt;
  }
  const std::size_t end = dom.find('>', at);
  if (end == std::string::npos) {
    return std::nullopt;
  }
  return std::make_pair(dom.substr(at, end - at), end);
}

std::optional<std::string> domText(const std::string& dom, const std::string& id) {
  const auto tag = openingTag(dom, id);
  if (!tag) {
    return std::nullopt;
  }
  const std::size_t close = dom.find('<', tag->second + 1);
  if (close == std::string::npos) {
    return std::nullopt;
  }
  return dom.substr(tag->second + 1, close - tag->second - 1);
}

std::optional<cv::Rect> canvasRect(const std::string& dom, const std::string& id) {
  const auto tag = openingTag(dom, id);
  if (!tag) {
    return std::nullopt;
  }
  const std::string key = "data-rect=\"";
  const std::size_t at = tag->first.find(key);
  if (at == std::string::npos) {
    return std::nullopt;
  }
  std::istringstream in(tag->first.substr(at + key.size()));
  int v[4] = {};
  char comma = 0;
  if (!(in >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3])) {
    return std::nullopt;
  }
  return cv::Rect(v[0], v[1], v[2], v[3]);
}

// The page's field-line colour, pure cyan (view_page.cpp), with some room for anti-aliasing.
bool isLine(const cv::Vec3b& bgr) {
  return bgr[0] > 180 && bgr[1] > 180 && bgr[2] < 90;
}

// The fraction of points on the segment a-b (world, m) that have a line pixel within 2 pixels,
// the canvas drawing the carpet at 80 pixels per metre (view_page.cpp).
double lineFraction(const cv::Mat& shot, const cv::Rect& canvas, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b) {
  const grid::FieldGeometry field;
  const Eigen::Vector2d origin = field.carpetOrigin();
  const double ppm = canvas.width / field.carpetSize().x();
  int hits = 0;
  constexpr int kPoints = 60;
  for (int i = 0; i < kPoints; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (i + 0.5) / kPoints;
    const int x = canvas.x + static_cast<int>(std::lround((p.x() - origin.x()) * ppm));
    const int y =
        canvas.y + canvas.height - static_cast<int>(std::lround((p.y() - origin.y()) * ppm));
    bool hit = false;
    for (int dy = -2; dy <= 2 && !hit; ++dy) {
      for (int dx = -2; dx <= 2 && !hit; ++dx) {
        hit = isLine(shot.at<cv::Vec3b>(y + dy, x + dx));
      }
    }
    hits += hit ? 1 : 0;
  }
  return static_cast<double>(hits) / kPoints;
}

std::uint64_t cpuTicks(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream rest(text.substr(text.rfind(')') + 2));
  std::string field;
  std::uint64_t utime = 0;
  std::uint64_t stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) {
      utime = std::stoull(field);
    } else if (i == 15) {
      stime = std::stoull(field);
    }
  }
  return utime + stime;
}

TEST(ViewBrowser, PageDrawsEachRobotsMapsAndShowsTheServicesNumbers) {
  const std::optional<fs::path> browser = findChromium();
  if (!browser) {
    GTEST_SKIP() << "chromium is not installed (Debian package chromium; services/bootstrap "
                    "installs it)";
  }
  fs::create_directories(kArtefacts);
  LoopbackTeam team({.domain = kDomain, .robots = kRobots, .name = "view"});
  team.startAll();
  // A fresh log: the address is read from it, and an older run's must not be taken for it.
  fs::remove(kArtefacts / "gridgaze-view.log");
  ChildProcess viewer("view",
                      {(kBin / "gridgaze-view").string(), "--team", "1", "--domain",
                       std::to_string(kDomain), "--port", "0"},
                      (kArtefacts / "gridgaze-view.log").string());

  // The view prints its address once it listens.
  std::string url;
  const std::string prefix = "http://127.0.0.1:";
  for (const auto deadline = Clock::now() + 15s; url.empty() && Clock::now() < deadline;) {
    const std::string log = viewer.log();
    const std::size_t at = log.find(prefix);
    const std::size_t slash = at == std::string::npos ? at : log.find('/', at + prefix.size());
    if (slash != std::string::npos) {
      url = log.substr(at, slash + 1 - at);
    } else {
      ASSERT_TRUE(viewer.running()) << viewer.log();
      std::this_thread::sleep_for(50ms);  // polling a file for a line: no event to wait on
    }
  }
  ASSERT_FALSE(url.empty()) << viewer.log();

  // Every robot cycling and with both maps published (item 2: the gaze's entropy map).
  Statuses statuses;
  ASSERT_TRUE(team.waitForStatus(statuses, 30s, [](const Statuses& s) {
    for (int r = 1; r <= kRobots; ++r) {
      for (const char* service : {"mapper", "gaze"}) {
        const auto it = s.find({r, service});
        if (it == s.end() || it->second->cycles < 30) {
          return false;
        }
      }
    }
    return true;
  })) << team.allLogs();
  auto entropy = gdds::makeTeamReader<gdds::TopicId::EntropyMap>(team.participant());
  gdds::WaitSet waitset(team.participant());
  waitset.attach(entropy.dataCondition(), 1);
  std::set<int> entropyRobots;
  for (const auto deadline = Clock::now() + 15s;
       entropyRobots.size() < kRobots && Clock::now() < deadline;) {
    waitset.wait(500ms);
    for (auto& r : entropy.take()) {
      if (!r.valid()) {
        continue;
      }
      ASSERT_FALSE(gdds::validate(*r.sample));
      EXPECT_EQ(r.sample->kind, gridgaze_GRID_ENTROPY);
      EXPECT_EQ(r.sample->encoding, gridgaze_GRID_ENCODING_UINT8_ZSTD);
      const std::vector<float> values = gdds::gridValues(*r.sample);
      // Unknown cells hold H(0.5) = 1 bit: 1 / 3 of the full scale, as UINT8 85 / 255.
      EXPECT_GT(*std::max_element(values.begin(), values.end()), 0.9 / gdds::kEntropyMapFullScale);
      entropyRobots.insert(r.sample->robot);
    }
  }
  ASSERT_EQ(entropyRobots.size(), static_cast<std::size_t>(kRobots));
  ASSERT_TRUE(team.waitForGrid(true, kRobots, 10s, [](const gridgaze_Grid&) { return true; }));

  // Robot 1's mapper statuses as they arrive (cycles, arrival), while Chromium loads the page and
  // dumps its DOM after 5 events: the page must show one of them, with the rate those two
  // statuses give (its cycles since the previous one over their arrival times, as the view
  // measures it; both processes receive the same samples within milliseconds).
  const std::uint64_t cpu0 = cpuTicks(viewer.pid());
  const auto wall0 = Clock::now();
  std::vector<std::pair<std::uint64_t, Clock::time_point>> history;
  const auto record = [&](const Statuses& s) {
    const std::uint64_t cycles = s.at({1, "mapper"})->cycles;
    if (history.empty() || history.back().first != cycles) {
      history.emplace_back(cycles, Clock::now());
    }
    return false;
  };
  record(statuses);
  auto dumping = std::async(std::launch::async,
                            [&] { return chromium(*browser, "--dump-dom", url + "?settle=5"); });
  while (dumping.wait_for(0s) != std::future_status::ready) {
    team.waitForStatus(statuses, 200ms, record);
  }
  const std::string dom = dumping.get();
  team.waitForStatus(statuses, 1500ms, [&](const Statuses& s) {
    record(s);
    return history.size() >= 2 && history.back().second > Clock::now() - 100ms;
  });
  std::ofstream(kArtefacts / "view_browser_dom.html") << dom;

  const auto events = domText(dom, "events");
  ASSERT_TRUE(events) << dom.substr(0, 2000);
  EXPECT_GE(std::stoi(*events), 5) << "the page took fewer events than it waited for";
  const auto updates = domText(dom, "update-rate");
  ASSERT_TRUE(updates);
  const auto cycles = domText(dom, "svc-1-mapper-cycles");
  ASSERT_TRUE(cycles) << dom.substr(0, 4000);
  const auto shown = std::find_if(history.begin(), history.end(),
                                  [&](const auto& h) { return h.first == std::stoull(*cycles); });
  ASSERT_NE(shown, history.end()) << "the page shows " << *cycles << " cycles, DDS delivered "
                                  << history.front().first << " .. " << history.back().first;
  ASSERT_NE(shown, history.begin()) << "the page's status came before the test's first";
  const double span = std::chrono::duration<double>(shown->second - (shown - 1)->second).count();
  const double rate = static_cast<double>(shown->first - (shown - 1)->first) / span;
  const auto pageRate = domText(dom, "svc-1-mapper-rate");
  ASSERT_TRUE(pageRate);
  EXPECT_NEAR(std::stod(*pageRate), rate, 0.1 * rate + 0.1)
      << "page " << *pageRate << " Hz, the statuses' " << rate << " Hz over " << span << " s";
  for (int r = 1; r <= kRobots; ++r) {
    for (const char* service : {"mapper", "gaze"}) {
      EXPECT_TRUE(domText(dom, "svc-" + std::to_string(r) + "-" + service + "-rejected"))
          << service << r;
    }
  }
  EXPECT_TRUE(domText(dom, "svc-0-world-latency"));

  const fs::path shot = kArtefacts / "view_browser.png";
  fs::remove(shot);
  chromium(*browser, "--screenshot=" + shot.string(), url + "?settle=5");
  const std::uint64_t cpu1 = cpuTicks(viewer.pid());
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  std::cout << "view_browser: screenshot " << shot.string() << ", DOM "
            << (kArtefacts / "view_browser_dom.html").string() << "\n"
            << "view_browser: page updates " << *updates << "/s; gridgaze-view CPU "
            << 100.0 * static_cast<double>(cpu1 - cpu0) /
                   static_cast<double>(sysconf(_SC_CLK_TCK)) / wall
            << " % of a core over " << wall << " s with two pages loaded\n";
  const cv::Mat image = cv::imread(shot.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << "no screenshot at " << shot;

  const grid::FieldDimensions d;
  const double hx = d.fieldLength / 2;
  const double hy = d.fieldWidth / 2;
  for (int r = 1; r <= kRobots; ++r) {
    for (const std::string kind : {"occ", "ent"}) {
      const std::string id = kind + "-" + std::to_string(r);
      const auto rect = canvasRect(dom, id);
      ASSERT_TRUE(rect) << id;
      ASSERT_LE(rect->br().x, image.cols);
      ASSERT_LE(rect->br().y, image.rows);
      const cv::Mat canvas = image(*rect);
      // Not blank: the map's cells give many colours and contrast.
      cv::Scalar mean;
      cv::Scalar deviation;
      cv::meanStdDev(canvas, mean, deviation);
      EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 30.0) << id;
      // The field lines where the field's lines are: the touch lines, the goal lines and the
      // centre line (kept 0.3 m clear of the corners and the centre circle's crossing).
      EXPECT_GT(lineFraction(image, *rect, {-hx + 0.3, -hy}, {hx - 0.3, -hy}), 0.8) << id;
      EXPECT_GT(lineFraction(image, *rect, {-hx + 0.3, hy}, {hx - 0.3, hy}), 0.8) << id;
      EXPECT_GT(lineFraction(image, *rect, {-hx, -hy + 0.3}, {-hx, hy - 0.3}), 0.8) << id;
      EXPECT_GT(lineFraction(image, *rect, {hx, -hy + 0.3}, {hx, hy - 0.3}), 0.8) << id;
      EXPECT_GT(lineFraction(image, *rect, {0.0, 0.7}, {0.0, hy - 0.1}), 0.8) << id;
      // ... and not between them: a parallel 0.9 m beside the centre line, between the centre
      // circle (0.6 m) and the goal area (2.4 m).
      EXPECT_LT(lineFraction(image, *rect, {0.9, -hy + 0.3}, {0.9, hy - 0.3}), 0.1) << id;
      // The robot's pose: red pixels (#ff2020).
      int red = 0;
      for (int y = 0; y < canvas.rows; ++y) {
        for (int x = 0; x < canvas.cols; ++x) {
          const cv::Vec3b& p = canvas.at<cv::Vec3b>(y, x);
          red += p[2] > 220 && p[1] < 60 && p[0] < 60 ? 1 : 0;
        }
      }
      EXPECT_GT(red, 20) << id << ": no robot drawn";
    }
  }

  EXPECT_EQ(viewer.stop(SIGTERM, 5s), 0) << viewer.log();
  std::string why;
  EXPECT_TRUE(team.stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
