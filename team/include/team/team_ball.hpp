// TeamBall: the team's ball model (thesis 8.1: robots exchange what they perceive, and
// MapObjects "predict future states ... based on a system model"). Each teammate's ball, as its
// share carries it, is predicted to the receiver's time with the constant-velocity model of
// kalman_filter.hpp, its covariance inflated by its age and by the sender's localization
// reliability, gated by its Mahalanobis distance and fused with the own ball by Kalman updates.
// The MappingStage hands the gaze this team ball where the robot's own ball is invalid.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>

#include "grid/mapping_parameters.hpp"
#include "grid/percepts.hpp"
#include "team/share_codec.hpp"
#include "team/team_parameters.hpp"

namespace team {

// What the team ball needs from team.yaml and table 6.1 (defaults: TeamParameters', stated there
// once, and max-teammodel-age).
struct TeamBallSettings {
  double velocityStdDev = TeamParameters{}.teamBallVelocityStdDev;        // m/s
  double accelerationStdDev = TeamParameters{}.ballAccelerationStdDev;    // m/s²
  double gateProbability = TeamParameters{}.teamBallGateProbability;      // [0, 1)
  double validityDecayTime = TeamParameters{}.teamBallValidityDecayTime;  // s
  double ownMinValidity = TeamParameters{}.teamBallOwnMinValidity;        // [0, 1]
  double maxAge = grid::MappingParameters{}.maxTeammodelAge;              // s

  static TeamBallSettings from(const TeamParameters& team, const grid::MappingParameters& mapping);
  // χ²₂ quantile of gateProbability in closed form, −2·ln(1 − p) (DESIGN.md, 6.21).
  double gate() const;
  bool operator==(const TeamBallSettings&) const = default;
};

// One ball estimate at the receiver's time: what fuse() works on.
struct BallEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        // m, world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();        // m/s
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m², the position's
  double validity = 0.0;                                     // [0, 1]
};

class TeamBall {
 public:
  explicit TeamBall(const TeamBallSettings& settings = {});

  // The ball of a teammate's share that the TeamFusion accepted (the share's robot, its time in
  // the receiver's clock, FusionResult::time, and the sender's localization reliability). A
  // share without a ball leaves the teammate's last ball as it is; an older share than the one
  // held is ignored.
  void receive(std::uint16_t robot, const ShareBall& ball, double shareTime, double reliability);
  // The teammate left (liveliness lost, forgotten): its ball no longer counts.
  void forget(std::uint16_t robot);
  void clear();

  // A teammate's ball at `now`: position + velocity·dt; covariance
  // (Σ + σv²·dt²·I + σa²·dt⁴/4·I) / r with dt = now − its time (≥ 0), σv the velocity error the
  // share does not carry (team-ball-velocity-std-dev), σa ball-acceleration-std-dev, r the
  // sender's reliability (its information counts r times); validity v − dt / T
  // (team-ball-validity-decay-time), at least 0. Empty when it is no longer valid or older than
  // max-teammodel-age.
  std::optional<BallEstimate> teammate(std::uint16_t robot, double now) const;

  struct Result {
    bool valid = false;         // some estimate took part
    grid::BallModel ball;       // at `now`; validity = the largest validity that took part
    bool ownTookPart = false;   // the own ball was valid enough to take part and gate
    int teammatesFused = 0;     // teammates' balls within the gate
    int teammatesRejected = 0;  // teammates' balls outside it (outliers)
  };
  // Fuses the teammates' balls at `now` with `own` (the own ball at `now`, or null). The own
  // ball takes part when its validity is at least team-ball-own-min-validity; it is then the
  // reference each teammate's ball is gated against: d² = (z − x)ᵀ(P + R)⁻¹(z − x) ≤ χ²₂(p).
  // Without it, the reference is the teammate's ball that most others fall within the gate of
  // (ties: the smaller det Σ, then the lower robot id). Each gated ball is a Kalman update of
  // the position (K = P(P + R)⁻¹, x += K(z − x), P = (I − K)P, in robot order; the result does
  // not depend on it); the velocity, whose covariance a share does not carry, takes the same
  // gain. Outliers are counted once per teammate's share (rejectedBalls()).
  Result fuse(double now, const grid::BallModel* own);

  // Teammates' balls received, and how many of those were judged in a fuse() as outliers or
  // fused (each ball counted once, the first time it was judged).
  std::uint64_t receivedBalls() const { return received_; }
  std::uint64_t rejectedBalls() const { return rejected_; }
  std::uint64_t fusedBalls() const { return fused_; }
  const TeamBallSettings& settings() const { return settings_; }

 private:
  struct Mate {
    double shareTime = 0.0;
    grid::BallModel ball;  // at its own time
    double reliability = 1.0;
    bool judged = false;  // counted as fused or rejected
  };
  TeamBallSettings settings_;
  std::map<std::uint16_t, Mate> mates_;
  std::uint64_t received_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t fused_ = 0;
};

}  // namespace team
