// What a pipeline stage tells the service that runs it, besides its outputs: the inputs it
// refused in a step (reason key and detail, counted in gridgaze/status' rejections) and its
// running counters (gridgaze/status' stats).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pipeline {

struct Rejection {
  std::string reason;  // stable snake_case key, e.g. "team_share_out_of_order"
  std::string detail;  // names the field and the values, for the log
};

struct Statistic {
  std::string name;  // stable snake_case key, e.g. "shares_fused"
  std::uint64_t value = 0;
};

// Collects one step's refusals; the stage clears it at the start of each step.
class Rejections {
 public:
  void add(std::string reason, std::string detail = "") {
    list_.push_back({std::move(reason), std::move(detail)});
  }
  void clear() { list_.clear(); }
  const std::vector<Rejection>& list() const { return list_; }

 private:
  std::vector<Rejection> list_;
};

}  // namespace pipeline
