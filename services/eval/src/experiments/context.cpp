#include "eval/experiments.hpp"
#include "eval/markdown.hpp"

namespace eval {

Durations durationsFor(bool quick) {
  return Durations{.runtime = quick ? 20.0 : 60.0,
                   .validity = 10.0,
                   .accuracy = 20.0,
                   .coverage = quick ? 30.0 : 60.0,
                   .team = quick ? 30.0 : 60.0};
}

Progress::Progress(std::ostream* out, int total) : out_(out), total_(total), start_(Clock::now()) {}

void Progress::done(const std::string& what) {
  ++count_;
  if (out_ != nullptr) {
    *out_ << "[" << count_ << "/" << total_ << " " << format(elapsed(), 1) << " s] " << what
          << std::endl;
  }
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace eval
