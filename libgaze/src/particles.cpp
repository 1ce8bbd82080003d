#include "gaze/particles.hpp"

namespace gaze {

const char* toString(ParticleOrigin origin) {
  switch (origin) {
    case ParticleOrigin::Seed:
      return "seed";
    case ParticleOrigin::Map:
      return "map";
    case ParticleOrigin::Ball:
      return "ball";
    case ParticleOrigin::Front:
      return "front";
  }
  return "unknown";
}

void ParticleList::reset(int capacity, double minDistanceCells) {
  slots_.resize(static_cast<std::size_t>(std::max(capacity, 0)));
  if (forced_.capacity() < 2) {
    forced_.reserve(2);
  }
  forced_.clear();
  count_ = 0;
  moves_ = 0;
  haveBlocker_ = false;
  minDistance_ = std::max(minDistanceCells, 0.0);
  minDistance2_ = minDistance_ * minDistance_;
}

void ParticleList::addForced(const Particle& particle) {
  forced_.push_back(particle);
}

bool ParticleList::seed(const Particle& particle) {
  if (count_ >= static_cast<int>(slots_.size())) {
    return false;
  }
  for (const Particle& f : forced_) {
    if (conflicts(f.cell, particle.cell)) {
      return false;
    }
  }
  for (int i = 0; i < count_; ++i) {
    if (conflicts(slots_[i].cell, particle.cell)) {
      return false;
    }
  }
  insertSorted(particle);
  return true;
}

bool ParticleList::offerSlow(const Particle& candidate) {
  if (slots_.empty()) {
    return false;
  }
  auto block = [&](const Particle& by) {
    blocker_ = by.cell;
    blockerEntropy_ = by.entropy;
    blockerWeight_ = by.weight;
    haveBlocker_ = true;
    return false;
  };
  for (const Particle& f : forced_) {
    if (conflicts(f.cell, candidate.cell)) {
      return block(Particle{f.cell, 1e30F, 1e30F, f.origin});  // forced: blocks everything
    }
  }
  // Every free particle within the minimum distance must be worse than the candidate.
  bool anyConflict = false;
  for (int i = 0; i < count_; ++i) {
    if (conflicts(slots_[i].cell, candidate.cell)) {
      if (!particleLess(slots_[i], candidate)) {
        return block(slots_[i]);
      }
      anyConflict = true;
    }
  }
  if (anyConflict) {
    int kept = 0;
    for (int i = 0; i < count_; ++i) {
      if (!conflicts(slots_[i].cell, candidate.cell)) {
        slots_[kept++] = slots_[i];
      }
    }
    count_ = kept;
  } else if (count_ == static_cast<int>(slots_.size())) {
    // Full and no neighbour: the candidate beat the worst particle (the inline check), which
    // moves to the candidate's cell.
    if (!particleLess(slots_[count_ - 1], candidate)) {
      return false;
    }
    --count_;
  }
  insertSorted(candidate);
  ++moves_;
  // The blocker may just have been removed; keep the cache only while it is still a particle.
  if (haveBlocker_) {
    bool present = false;
    for (int i = 0; i < count_ && !present; ++i) {
      present = slots_[i].cell == blocker_;
    }
    for (const Particle& f : forced_) {
      present = present || f.cell == blocker_;
    }
    haveBlocker_ = present;
  }
  return true;
}

void ParticleList::insertSorted(const Particle& particle) {
  int i = count_;
  while (i > 0 && particleLess(slots_[i - 1], particle)) {
    slots_[i] = slots_[i - 1];
    --i;
  }
  slots_[i] = particle;
  ++count_;
}

}  // namespace gaze
