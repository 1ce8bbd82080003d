// The one page gridgaze-view serves (issue 18 item 1), embedded in the binary: HTML, CSS and the
// JavaScript that draws each robot's OccupancyGridMap and EntropyGridMap with the field lines,
// pose, field of view, balls, teammates, opponents, gaze target and candidates on canvases, and
// the services' table, from the server-sent events of /events.
#pragma once

#include <string>

namespace gridgaze::view {

// The page for `team`, with the field (fieldJson) and the update period (ms) built in. With
// settleEvents > 0 (the page asked for as /?settle=N) its loading ends only when /settle answers,
// after N more events (headless browsers take their picture at the end of loading).
std::string pageHtml(int team, const std::string& fieldJson, int updatePeriodMs,
                     int settleEvents = 0);

}  // namespace gridgaze::view
