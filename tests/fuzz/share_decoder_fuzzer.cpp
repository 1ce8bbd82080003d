// libFuzzer target for the team share decoder and fusion (issue 7; DESIGN.md: bad input never
// crashes a service and never corrupts a map). Each input is one received share; beyond "no
// crash, no sanitizer report" it checks the decoder's promises and aborts when one breaks:
// - a refused share leaves the DynamicMapObjectList and the fusion's teammates untouched;
// - an accepted share has the receiver's geometry and only valid level values;
// - fusing and drawing it keeps every cell of the OccupancyGridMap a probability in [0, 1].
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "share_fuzz_input.hpp"
#include "team/team_fusion.hpp"

namespace {

void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace team;
  const TeamShare share = fuzz::shareFromFuzzInput(data, size);
  const grid::GridMapBase& map = fuzz::receiverMap();

  // The decoder on its own, judging the age by the clock offset a fresh fusion would take.
  FusionSettings settings;
  settings.team = 1;
  settings.robot = 1;
  const ClockOffsets::Judgement clock =
      ClockOffsets(settings.clock()).judge(share.robot, share.sourceTime, fuzz::kNow);
  static ShareDecoder decoder;
  DecodeContext context;
  context.team = 1;
  context.robot = 1;
  context.now = fuzz::kNow;
  context.clockOffset = clock.offset;
  context.maxAge = settings.maxTeammodelAge;
  context.maxClockSkew = settings.maxClockSkew;
  context.receiver = &map;
  const DecodeResult decoded = decoder.decode(share, context);
  check(decoded.ok() == decoded.share.has_value());
  if (decoded.ok()) {
    const ValueGrid& grid = decoded.share->grid;
    check(grid.cellCount() == std::size_t{share.width} * share.height);
    const Quantiser quantiser(static_cast<ShareEncoding>(share.encoding));
    for (const auto& cell : grid.cells()) {
      const float v = cell.getValue();
      check(v >= 0.0F && v <= 1.0F);
      check(v == grid::kUnknown || quantiser.decode(quantiser.encode(v)) == v);
    }
  }

  // Through the fusion into a map, as a mapper would.
  TeamFusion fusion(settings, map);
  grid::DynamicMapObjectList list;
  const FusionResult fused = fusion.receive(share, fuzz::kNow, list);
  // A well-formed share from a clock beyond share-max-clock-offset: the fusion's to refuse.
  const bool clockRefused = decoded.ok() && clock.reason == RejectReason::ClockOffset;
  check(clockRefused
            ? fused.reason == RejectReason::ClockOffset
            : fused.reason == decoded.reason || fused.reason == RejectReason::UnreliableSender);
  if (!decoded.ok() || clockRefused) {
    check(list.empty());
    check(fusion.teammates().empty());
    return 0;
  }
  fusion.refresh(fuzz::kNow, list);
  static grid::OccupancyGridMap occupancy(map);
  for (auto& cell : occupancy.cells()) {
    cell.setValue(0.3F);
  }
  list.drawInto(occupancy);
  for (const auto& cell : occupancy.cells()) {
    check(cell.getValue() >= 0.0F && cell.getValue() <= 1.0F);
  }
  return 0;
}
