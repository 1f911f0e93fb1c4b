#include "run/checkpoint.hpp"

#include "core/binary_io.hpp"

namespace millsim {

namespace {

constexpr std::string_view magic = "millsim checkpoint";
constexpr uint32_t format_version = 2; // 2: revolutions in parts

} // namespace

std::string encode_checkpoint(const Engine& engine, const RunState& state,
                              std::string_view scene_text, double wall_s) {
  BinaryWriter out;
  out.put_string(magic);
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
  return out.bytes();
}

double decode_checkpoint(std::string_view bytes, std::string_view scene_text, Engine& engine,
                         RunState& state) {
  try {
    BinaryReader in(bytes);
    if (in.get_string() != magic) throw CheckpointError("not a millsim checkpoint");
    if (in.get<uint32_t>() != format_version)
      throw CheckpointError("written in another checkpoint format");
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
    if (!in.at_end()) throw CheckpointError("has trailing data");
    return wall_s;
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(e.what());
  }
}

} // namespace millsim
