// Generates the charge of a mill slice: ball counts from the size distribution, and
// positions without overlap.
#pragma once

#include "core/balls.hpp"

#include <cstdint>
#include <vector>

namespace millsim {

struct SizeClass {
  double diameter;      // [m]
  double mass_fraction; // share of the charge's mass [1]
};

enum class Inertia { disc, sphere };

// I / (m r^2) of a ball: a disc's or a sphere's.
inline double inertia_factor(Inertia inertia) { return inertia == Inertia::disc ? 0.5 : 0.4; }

struct ChargeRecipe {
  std::vector<SizeClass> sizes;
  double filling;    // bed area / mill cross-section [1]
  double packing_2d; // areal solid fraction of the settled 2D bed [1]
  double density;    // ball material [kg/m^3]
  Inertia inertia;   // disc: m r^2 / 2; sphere: 2 m r^2 / 5
};

// Number of discs in a slice of cross-section `mill_area` [m^2] before rounding: the discs
// cover filling x packing_2d of it with the classes' number shares (below).
double ball_count_exact(const ChargeRecipe& recipe, double mill_area);

// Number of discs of each size class in a slice of cross-section `mill_area` [m^2]: the
// discs cover filling x packing_2d of it, split by number so that the spheres they stand
// for have the requested mass fractions (largest remainder rounding).
std::vector<int> ball_counts(const ChargeRecipe& recipe, double mill_area);

// The size classes in the order place_charge places them: largest first, classes of one
// diameter in the recipe's order. Ball b of the placed charge is of the class that holds it
// when each class of this order takes its count of balls in turn.
std::vector<size_t> placement_order(const ChargeRecipe& recipe);

// Places the balls at random without overlap inside a circle of radius `free_radius` [m]
// about the axis (the space the liner leaves), largest first. Deterministic for a seed.
// Throws std::runtime_error when they do not fit.
Balls place_charge(const ChargeRecipe& recipe, const std::vector<int>& counts, double free_radius,
                   uint64_t seed);

} // namespace millsim
