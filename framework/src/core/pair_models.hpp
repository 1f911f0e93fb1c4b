// Contact models per pair of materials, for a charge or a liner of more than one material.
#pragma once

#include "core/contact_batch_buffer.hpp"
#include "plugins/contact_model.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace millsim {

// What EngineSetup gives when the bodies are of several materials: the material of each ball
// and the model of each pair of materials. Empty (no ball materials): every ball-ball contact
// uses EngineSetup::ball_ball and every ball-liner contact EngineSetup::ball_liner.
struct ContactMaterials {
  std::vector<uint8_t> ball; // material of each ball, < ball_materials
  size_t ball_materials = 0;
  std::vector<std::shared_ptr<const ContactModel>> ball_ball; // [a * ball_materials + b], a <-> b
  std::vector<std::shared_ptr<const ContactModel>> ball_shell;  // [a]
  std::vector<std::shared_ptr<const ContactModel>> ball_lifter; // [a]
  bool empty() const { return ball_materials == 0; }
};

// The models of one pair class as a table (row: one body's material, column: the other's)
// and the evaluation of a batch whose contacts use several of them.
class PairModels {
public:
  PairModels() = default; // one model: the engine evaluates it itself
  // `table` has rows x columns cells (row-major); cells may share a model.
  PairModels(const std::vector<std::shared_ptr<const ContactModel>>& table, size_t columns);

  // More than one model: the batch's contacts must be sorted out (evaluate()).
  bool several() const { return models_.size() > 1; }
  uint8_t model_of(size_t row, size_t column) const { return cell_[row * columns_ + column]; }

  // Evaluates `batch`, contact c with the model model_of[c]: the contacts of each model are
  // gathered into a batch of their own, evaluated together and their outputs and history rows
  // written back in place. A law computes each contact on its own, so the results are those of
  // evaluating every contact in a batch of its model alone.
  void evaluate(millsim_contact_batch& batch, const uint8_t* model_of);

private:
  std::vector<std::shared_ptr<const ContactModel>> models_; // distinct
  std::vector<uint8_t> cell_;
  size_t columns_ = 0;
  ContactBatchBuffer part_;       // the contacts of one model
  std::vector<uint32_t> members_; // their places in the whole batch
};

} // namespace millsim
