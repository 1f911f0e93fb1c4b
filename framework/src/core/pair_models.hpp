// Contact models per pair of materials, for a charge or a liner of more than one material;
// one home for the 2D and the 3D engine.
#pragma once

#include "core/contact_batch_buffer.hpp"
#include "plugins/contact_model.hpp"

#include <algorithm>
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

  // The ball-liner models as a table: row a (the ball's material), column shell 0 / lifter 1.
  std::vector<std::shared_ptr<const ContactModel>> liner_table() const;
  // Throws std::invalid_argument unless the tables fit `balls` balls and every model of a
  // pair class has the history width (`width`: ContactModel::history_width or
  // history_width_3d) of that class's first model, `ball_ball` and `ball_liner` (null: no
  // liner).
  void check(size_t balls, const ContactModel& ball_ball, const ContactModel* ball_liner,
             size_t (ContactModel::*width)() const) const;
};

// The models of one pair class as a table (row: one body's material, column: the other's).
class PairModelTable {
public:
  PairModelTable() = default; // one model: the engine evaluates it itself
  // `table` has rows x columns cells (row-major); cells may share a model.
  PairModelTable(const std::vector<std::shared_ptr<const ContactModel>>& table, size_t columns);

  // More than one model: the batch's contacts must be sorted out (evaluate()).
  bool several() const { return models_.size() > 1; }
  uint8_t model_of(size_t row, size_t column) const { return cell_[row * columns_ + column]; }
  // The model of a cell; `single` for a table of one model that the engine evaluates itself.
  const ContactModel& model(size_t row, size_t column, const ContactModel& single) const {
    return models_.empty() ? single : *models_[model_of(row, column)];
  }

protected:
  std::vector<std::shared_ptr<const ContactModel>> models_; // distinct
  std::vector<uint8_t> cell_;
  size_t columns_ = 0;
};

inline void evaluate_model(const ContactModel& model, millsim_contact_batch& batch) {
  model.evaluate(batch);
}
inline void evaluate_model(const ContactModel& model, millsim_contact_batch_3d& batch) {
  model.evaluate_3d(batch);
}

// The evaluation of a batch whose contacts use several models of the table: `Part` is the
// batch buffer of the engine's batch (ContactBatchBuffer in the plane, ContactBatch3dBuffer in
// space).
template <class Part> class PairModels : public PairModelTable {
public:
  using PairModelTable::PairModelTable;

  // Evaluates `batch`, contact c with the model model_of[c]: the contacts of each model are
  // gathered into a batch of their own, evaluated together and their outputs and history rows
  // written back in place. A law computes each contact on its own, so the results are those of
  // evaluating every contact in a batch of its model alone.
  template <class Batch> void evaluate(Batch& batch, const uint8_t* model_of);
  // Evaluates `batch` with `single` when the table holds one model (no materials), else each
  // contact c with the model of its cell: `cell_of(c)` gives the (row, column) materials of
  // its two bodies.
  template <class Batch, class CellOf>
  void evaluate_by_cell(const ContactModel& single, Batch& batch, const CellOf& cell_of);

private:
  Part part_;                     // the contacts of one model
  std::vector<uint32_t> members_; // their places in the whole batch
  std::vector<uint8_t> model_of_; // each contact's model, in evaluate_by_cell
};

template <class Part>
template <class Batch, class CellOf>
void PairModels<Part>::evaluate_by_cell(const ContactModel& single, Batch& batch,
                                        const CellOf& cell_of) {
  if (!several()) return evaluate_model(single, batch);
  model_of_.resize(batch.count);
  for (size_t c = 0; c < batch.count; ++c) {
    const auto [row, column] = cell_of(c);
    model_of_[c] = model_of(row, column);
  }
  evaluate(batch, model_of_.data());
}

template <class Part>
template <class Batch>
void PairModels<Part>::evaluate(Batch& batch, const uint8_t* model_of) {
  // Doubles a contact of the vector quantities: 1 in the plane, 3 in space.
  constexpr size_t k = Part::components;
  const size_t width = batch.history_stride;
  part_.history_width = width;
  for (size_t m = 0; m < models_.size(); ++m) {
    members_.clear();
    for (size_t c = 0; c < batch.count; ++c)
      if (model_of[c] == m) members_.push_back(static_cast<uint32_t>(c));
    if (members_.empty()) continue;
    if (members_.size() == batch.count) {
      evaluate_model(*models_[m], batch);
      return;
    }
    const size_t n = members_.size();
    part_.resize(n);
    for (size_t p = 0; p < n; ++p) {
      const size_t c = members_[p];
      part_.overlap[p] = batch.overlap[c];
      part_.overlap_rate[p] = batch.overlap_rate[c];
      std::copy_n(batch.tangential_velocity + k * c, k, part_.tangential_velocity.data() + k * p);
      std::copy_n(batch.relative_spin + k * c, k, part_.relative_spin.data() + k * p);
      if constexpr (k == 3) std::copy_n(batch.normal + 3 * c, 3, part_.normal.data() + 3 * p);
      part_.r_eff[p] = batch.r_eff[c];
      part_.m_eff[p] = batch.m_eff[c];
      std::copy_n(batch.history + c * width, width, part_.history.data() + p * width);
    }
    Batch view = part_.view(batch.dt);
    evaluate_model(*models_[m], view);
    for (size_t p = 0; p < n; ++p) {
      const size_t c = members_[p];
      batch.force_normal[c] = part_.force_normal[p];
      std::copy_n(part_.force_tangential.data() + k * p, k, batch.force_tangential + k * c);
      std::copy_n(part_.torque_rolling.data() + k * p, k, batch.torque_rolling + k * c);
      batch.work_normal_damping[c] = part_.work_normal_damping[p];
      batch.work_tangential_damping[c] = part_.work_tangential_damping[p];
      batch.work_friction_slip[c] = part_.work_friction_slip[p];
      std::copy_n(part_.history.data() + p * width, width, batch.history + c * width);
    }
  }
}

} // namespace millsim
