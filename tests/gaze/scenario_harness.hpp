// The harness of the 7.4/7.5 scenario tests: a head behaviour on the simulated world with the
// mapping pipeline in the loop, sampled every 500 ms as 7.4 measures (ball validity, field and
// front observed), with the staring measure of 7.5. The code is the evaluation's
// (services/eval/include/eval/coverage.hpp, issue 8), so that these tests and gridgaze-eval
// measure alike; this header keeps the tests' names for it.
#pragma once

#include "eval/coverage.hpp"
#include "eval/world_pipeline.hpp"

namespace gaze::test {

using eval::Coverage;
using eval::observed;
using eval::panEntropy;
using eval::RunOptions;
using eval::RunResult;
using eval::runScenario;
using eval::staringShare;

}  // namespace gaze::test
