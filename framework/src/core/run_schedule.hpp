// What a mill run is asked to do and what it records: the schedule (settle with the mill
// standing, turn it, discard the first revolutions, measure the rest) and each revolution's
// energy ledger. Plain data that set-up writes and outputs read; run/mill_run.hpp carries
// the schedule out.
#pragma once

#include "core/energy_ledger.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace millsim {

// How the end of the warm-up is found among the turning revolutions.
enum class WarmUp {
  fixed, // the first settle_revolutions are discarded, the rest measured
  mser,  // after those, the MSER rule on the measured parts' power discards more, if needed
};

struct RunSchedule {
  double settle_time;     // with the mill standing [s]
  int settle_revolutions; // turning, discarded
  int revolutions;        // turning, measured (at most, with target_ci)
  double mill_omega;      // [rad/s]
  // > 0: stop once the measured revolutions' power (dissipation) has a 95 % half-width of at
  // most this fraction of its mean, after at least target_ci_min_revolutions; 0: off [1]
  double target_ci = 0.0;
  WarmUp warm_up = WarmUp::fixed;
};

inline constexpr int target_ci_min_revolutions = 3;

// Each revolution is also recorded in this many parts of (nearly) equal step counts, so that
// the power's interval can come from overlapping one-revolution batches (batch_means.hpp).
inline constexpr int parts_per_revolution = 8;

struct RevolutionPart {
  double dissipated; // in all contacts [J]
  double liner_work; // done by the liner on the charge [J]
  double duration;   // [s]
};

struct RevolutionRecord {
  int index;           // 1-based, counted from the start of turning
  bool measured;       // false for the discarded settling revolutions
  double t_begin;      // [s]
  double t_end;        // [s]
  EnergyLedger energy; // what happened during this revolution
  double max_overlap_ratio;
  std::array<RevolutionPart, parts_per_revolution> parts; // the same, part by part
};

// What the MSER rule (stats/mser.hpp) finds in the dissipated power of the measured
// revolutions' parts, in time order: the parts that still belong to the warm-up, rounded up
// to whole revolutions so that every figure of a revolution is kept or dropped together.
struct WarmUpFinding {
  int parts = 0;       // parts the rule discards
  int revolutions = 0; // measured revolutions that hold them
};

// Revolutions with `measured` set, at least two, else nothing is found.
WarmUpFinding mser_warm_up(const std::vector<RevolutionRecord>& revolutions);

// The revolutions the power is computed from: the measured ones, less those the MSER rule
// finds when the schedule asks for it.
std::vector<RevolutionRecord> counted_revolutions(const std::vector<RevolutionRecord>& revolutions,
                                                  WarmUp rule);

// Steps done when turning revolution `rev` ends (rev = 0: when turning starts), at time step
// `dt`; measurement starts at revolution_end_step(s, dt, s.settle_revolutions).
uint64_t revolution_end_step(const RunSchedule& s, double dt, int rev);

} // namespace millsim
