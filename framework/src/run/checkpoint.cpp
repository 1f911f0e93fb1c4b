#include "run/checkpoint.hpp"

#include "core/binary_io.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <string>

namespace millsim {

namespace {

// The magic word says which engine wrote the checkpoint; the 2D one's is the original.
template <class E> constexpr std::string_view magic = "millsim checkpoint";
template <> constexpr std::string_view magic<Engine3d> = "millsim 3d checkpoint";
template <class E>
constexpr std::string_view engine_name = "the 2D engine (model.kind = \"slice_2d\")";
template <>
constexpr std::string_view engine_name<Engine3d> = "the 3D engine (model.kind = \"slab_3d\")";

// Refuses the other engine's checkpoint by name, anything else as not a checkpoint.
template <class E, class Other> void check_magic(const std::string& word) {
  if (word == magic<E>) return;
  if (word == magic<Other>)
    throw CheckpointError(std::string("written by ").append(engine_name<Other>).append(
        ", but this scene runs on ").append(engine_name<E>).append(
        "; rerun without --resume or with the scene that wrote it"));
  throw CheckpointError("not a millsim checkpoint");
}

// 2: revolutions in parts; 3: a checksum at the end, the contents checked for plausibility;
// 4: the energy ledger holds a fourth pair class (a 3D mill's end walls); 5: the 3D engine's
// ball numbers (Engine3d::ball_ids()) and neighbour-list rebuilds
constexpr uint32_t format_version = 5;
constexpr size_t checksum_size = sizeof(uint64_t);

bool finite(const EnergyLedger& e) {
  for (const auto& by_mode : e.dissipated)
    for (const double w : by_mode)
      if (!std::isfinite(w)) return false;
  return std::isfinite(e.liner_work);
}

// The run protocol's state must fit the engine's: revolutions numbered 1, 2, ... in time
// order, all before the engine's time, and finite energies.
template <class E> void check_plausible(const RunState& state, const E& engine) {
  const double now = engine.time();
  double previous_end = 0.0;
  for (size_t k = 0; k < state.revolutions.size(); ++k) {
    const RevolutionRecord& r = state.revolutions[k];
    if (r.index != static_cast<int>(k) + 1 || !(r.t_begin >= previous_end) ||
        !(r.t_end > r.t_begin) || !(r.t_end <= now) || !finite(r.energy) ||
        !std::isfinite(r.max_overlap_ratio))
      throw CheckpointError("holds an implausible record of revolution " + std::to_string(k + 1));
    for (const RevolutionPart& p : r.parts)
      if (!std::isfinite(p.dissipated) || !std::isfinite(p.liner_work) || !(p.duration >= 0.0))
        throw CheckpointError("holds an implausible part of revolution " + std::to_string(k + 1));
    previous_end = r.t_end;
  }
  if (!(state.revolution_start_time >= 0.0) || !(state.revolution_start_time <= now) ||
      !(state.part_start_time >= 0.0) || !(state.part_start_time <= now) ||
      !finite(state.revolution_start_ledger) || !finite(state.part_start_ledger) ||
      !(state.overlap_ratio >= 0.0) || !std::isfinite(state.overlap_ratio))
    throw CheckpointError("holds an implausible state of the revolution in progress");
}

// `extra` writes what the run knows beyond the engine and the protocol (the 3D bed), last.
template <class E>
std::string encode(const E& engine, const RunState& state, std::string_view scene_text,
                   double wall_s, const std::function<void(BinaryWriter&)>& extra = {}) {
  BinaryWriter out;
  out.put_string(magic<E>);
  out.put(format_version);
  out.put_string(MILLSIM_VERSION);
  out.put_string(scene_text);
  out.put(wall_s);
  out.put_vector(state.revolutions);
  out.put(state.revolution_start_ledger);
  out.put(state.revolution_start_time);
  out.put(state.overlap_ratio);
  out.put(state.parts);
  out.put(state.parts_done);
  out.put(state.part_start_ledger);
  out.put(state.part_start_time);
  engine.save(out);
  if (extra) extra(out);
  std::string bytes = out.bytes();
  const uint64_t checksum = fnv1a_64(bytes);
  bytes.append(reinterpret_cast<const char*>(&checksum), checksum_size);
  return bytes;
}

template <class E, class Other>
double decode(std::string_view bytes, std::string_view scene_text, E& engine, RunState& state,
              const std::function<void(BinaryReader&)>& extra = {}) {
  try {
    BinaryReader in(bytes);
    check_magic<E, Other>(in.get_string());
    if (const auto version = in.get<uint32_t>(); version != format_version)
      throw CheckpointError("written in checkpoint format " + std::to_string(version) +
                            " (by another millsim version); this millsim reads format " +
                            std::to_string(format_version) + " only: rerun without --resume");
    uint64_t stored = 0;
    if (bytes.size() < checksum_size) throw CheckpointError("the checkpoint is truncated");
    std::memcpy(&stored, bytes.data() + bytes.size() - checksum_size, checksum_size);
    if (stored != fnv1a_64(bytes.substr(0, bytes.size() - checksum_size)))
      throw CheckpointError("is damaged: its checksum does not match its contents (a partial "
                            "copy or a changed byte); rerun without --resume");
    in = BinaryReader(bytes.substr(0, bytes.size() - checksum_size));
    in.get_string();
    in.get<uint32_t>();
    if (const std::string version = in.get_string(); version != MILLSIM_VERSION)
      throw CheckpointError("written by millsim " + version + ", this is millsim " +
                            MILLSIM_VERSION + "; rerun without --resume");
    if (in.get_string() != scene_text)
      throw CheckpointError("written for another scene (or other --set values); rerun "
                            "without --resume or with the original scene");
    const double wall_s = in.get<double>();
    state.revolutions = in.get_vector<RevolutionRecord>();
    state.revolution_start_ledger = in.get<EnergyLedger>();
    state.revolution_start_time = in.get<double>();
    state.overlap_ratio = in.get<double>();
    state.parts = in.get<decltype(state.parts)>();
    state.parts_done = in.get<int>();
    state.part_start_ledger = in.get<EnergyLedger>();
    state.part_start_time = in.get<double>();
    if (state.parts_done < 0 || state.parts_done >= parts_per_revolution)
      throw CheckpointError("holds a revolution part count out of range");
    engine.restore(in);
    if (extra) extra(in);
    if (!in.at_end()) throw CheckpointError("has trailing data");
    if (!(wall_s >= 0.0) || !std::isfinite(wall_s))
      throw CheckpointError("holds an implausible wall time");
    check_plausible(state, engine);
    return wall_s;
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(e.what());
  }
}

} // namespace

std::string encode_checkpoint(const Engine& engine, const RunState& state,
                              std::string_view scene_text, double wall_s) {
  return encode(engine, state, scene_text, wall_s);
}

double decode_checkpoint(std::string_view bytes, std::string_view scene_text, Engine& engine,
                         RunState& state) {
  return decode<Engine, Engine3d>(bytes, scene_text, engine, state);
}

std::string encode_checkpoint(const Engine3d& engine, const RunState& state,
                              const std::optional<BedPacking>& bed, std::string_view scene_text,
                              double wall_s) {
  return encode(engine, state, scene_text, wall_s, [&](BinaryWriter& out) {
    out.put(static_cast<uint8_t>(bed ? 1 : 0));
    if (bed) out.put(*bed);
  });
}

double decode_checkpoint(std::string_view bytes, std::string_view scene_text, Engine3d& engine,
                         RunState& state, std::optional<BedPacking>& bed) {
  return decode<Engine3d, Engine>(bytes, scene_text, engine, state, [&](BinaryReader& in) {
    bed.reset();
    const auto has = in.get<uint8_t>();
    if (has > 1) throw CheckpointError("holds an implausible settled bed");
    if (has) bed = in.get<BedPacking>();
    if (bed && !(bed->solid_fraction >= 0.0 && bed->solid_fraction <= 1.0 &&
                 std::isfinite(bed->sampled_volume) && std::isfinite(bed->bed_top)))
      throw CheckpointError("holds an implausible settled bed");
  });
}

} // namespace millsim
