#include "plugins/in_process_law.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

namespace fs = std::filesystem;

namespace millsim {

namespace {

// One registered law: its callables, the C structs a manifest points to (into the owned
// strings), and the Plugin that handles alias.
struct Entry {
  InProcessLaw law;
  std::vector<millsim_param_spec> params;
  std::vector<millsim_history_spec> history;
  millsim_contact_law_api api{};
  millsim_plugin_manifest manifest{};
  std::optional<size_t> slot; // once one is taken
  std::optional<Plugin> plugin;
  ~Entry();
};

// The function pointers of a manifest carry no context, so each registered law gets a slot:
// a set of functions instantiated for that slot's index that look the law up here.
std::array<std::atomic<const Entry*>, max_in_process_laws>& slots() {
  static std::array<std::atomic<const Entry*>, max_in_process_laws> table{};
  return table;
}

std::mutex& table_mutex() {
  static std::mutex m;
  return m;
}

// Registered laws by name (guarded by table_mutex).
std::map<std::string, std::shared_ptr<Entry>, std::less<>>& by_name() {
  static std::map<std::string, std::shared_ptr<Entry>, std::less<>> table;
  return table;
}

Entry::~Entry() {
  if (slot) slots()[*slot].store(nullptr);
}

void copy_message(const std::string& message, char* error, size_t error_size) {
  if (error_size == 0) return;
  const size_t n = std::min(message.size(), error_size - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

template <size_t Slot>
int prepare_in_slot(const double* values, double* prepared, char* error, size_t error_size) {
  const Entry* e = slots()[Slot].load();
  std::string why;
  try {
    why = e->law.prepare(values, prepared);
  } catch (const std::exception& x) {
    why = x.what();
  } catch (...) {
    why = "prepare() threw";
  }
  if (why.empty()) return 0;
  copy_message(why, error, error_size);
  return 1;
}

template <size_t Slot>
void evaluate_in_slot(const double* prepared, millsim_contact_batch* batch) {
  slots()[Slot].load()->law.evaluate(prepared, *batch);
}

template <size_t Slot>
void time_scales_in_slot(const double* prepared, double m_eff, double m_eff_tangential,
                         double r_eff, double impact_velocity, double* contact_time,
                         double* critical_time_step) {
  slots()[Slot].load()->law.time_scales(prepared, m_eff, m_eff_tangential, r_eff,
                                        impact_velocity, *contact_time, *critical_time_step);
}

struct SlotFunctions {
  decltype(millsim_contact_law_api::prepare) prepare;
  decltype(millsim_contact_law_api::evaluate) evaluate;
  decltype(millsim_contact_law_api::time_scales) time_scales;
};

template <size_t... Slot>
constexpr std::array<SlotFunctions, sizeof...(Slot)> slot_functions(std::index_sequence<Slot...>) {
  return {SlotFunctions{&prepare_in_slot<Slot>, &evaluate_in_slot<Slot>,
                        &time_scales_in_slot<Slot>}...};
}

constexpr auto functions = slot_functions(std::make_index_sequence<max_in_process_laws>{});

bool plain_identifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// The manifest checks a loaded plugin gets, and the host's own: a name no plugin file on the
// standard search path has, and all three callables.
void check(const Entry& e, const fs::path& path) {
  const InProcessLaw& law = e.law;
  if (!plain_identifier(law.name))
    throw PluginError("an in-process contact law's name must be a plain identifier (letters, "
                      "digits, _), not '" + law.name + "'");
  for (const fs::path& dir : PluginRegistry::standard_search_path({})) {
    std::error_code ec;
    const fs::path file = dir / (law.name + ".so");
    if (fs::exists(file, ec))
      throw PluginError("cannot register the in-process contact law '" + law.name + "': " +
                        file.string() + " on the plugin search path has that name; choose "
                        "another name");
  }
  if (!law.prepare || !law.evaluate || !law.time_scales)
    throw PluginError("in-process contact law '" + law.name +
                      "' needs prepare, evaluate and time_scales");
  if (std::string problem = manifest_problem(&e.manifest, path); !problem.empty())
    throw PluginError(problem);
}

} // namespace

PluginHandle register_in_process_law(InProcessLaw law) {
  auto e = std::make_shared<Entry>();
  e->law = std::move(law);
  const InProcessLaw& l = e->law;
  for (const auto& p : l.params)
    e->params.push_back({p.name.c_str(), p.unit.c_str(), p.doc.c_str(), p.default_value,
                         p.min_value, p.max_value, p.flags});
  for (const auto& h : l.history)
    e->history.push_back({h.name.c_str(), h.unit.c_str(), h.parity});
  millsim_plugin_manifest& m = e->manifest;
  m.abi_major = MILLSIM_ABI_MAJOR;
  m.abi_minor = MILLSIM_ABI_MINOR;
  m.manifest_size = sizeof(millsim_plugin_manifest);
  m.param_spec_size = sizeof(millsim_param_spec);
  m.history_spec_size = sizeof(millsim_history_spec);
  m.contact_batch_size = sizeof(millsim_contact_batch);
  m.contact_law_api_size = sizeof(millsim_contact_law_api);
  m.primitive_size = sizeof(millsim_primitive);
  m.geometry_api_size = sizeof(millsim_geometry_api);
  m.history_spec_3d_size = sizeof(millsim_history_spec_3d);
  m.contact_batch_3d_size = sizeof(millsim_contact_batch_3d);
  m.contact_law_3d_api_size = sizeof(millsim_contact_law_3d_api);
  m.toolchain = "in-process";
  m.kind = MILLSIM_KIND_CONTACT_LAW;
  m.name = l.name.c_str();
  m.version = l.version.c_str();
  m.summary = l.summary.c_str();
  m.reference = l.reference.c_str();
  m.contact_law = &e->api;
  m.contact_law_3d = nullptr; // 2D scenes only
  e->api.n_params = e->params.size();
  e->api.params = e->params.data();
  e->api.n_history = e->history.size();
  e->api.history = e->history.data();
  e->api.prepared_size = l.prepared_size;
  // Placeholders for the checks; the slot's functions are set once a slot is taken.
  e->api.prepare = functions[0].prepare;
  e->api.evaluate = functions[0].evaluate;
  e->api.time_scales = functions[0].time_scales;
  const fs::path path = fs::path("<" + (l.origin.empty() ? std::string("in-process") : l.origin) +
                                 ">") /
                        l.name;
  check(*e, path);

  std::lock_guard lock(table_mutex());
  // A slot no live law holds: an entry clears its slot when the last handle to it goes.
  size_t slot = max_in_process_laws;
  for (size_t s = 0; s < max_in_process_laws && slot == max_in_process_laws; ++s) {
    const Entry* expected = nullptr;
    if (slots()[s].compare_exchange_strong(expected, e.get())) slot = s;
  }
  if (slot == max_in_process_laws) {
    throw PluginError("cannot register the in-process contact law '" + l.name + "': all " +
                      std::to_string(max_in_process_laws) +
                      " slots are held by laws still in use; unregister some");
  }
  e->slot = slot;
  e->api.prepare = functions[slot].prepare;
  e->api.evaluate = functions[slot].evaluate;
  e->api.time_scales = functions[slot].time_scales;
  e->plugin.emplace(nullptr, &e->manifest, path);
  by_name()[l.name] = e;
  return PluginHandle(e, &*e->plugin);
}

bool unregister_in_process_law(std::string_view name) {
  std::shared_ptr<Entry> held; // destroyed after the lock is released
  std::lock_guard lock(table_mutex());
  const auto it = by_name().find(name);
  if (it == by_name().end()) return false;
  held = std::move(it->second);
  by_name().erase(it);
  return true;
}

PluginHandle find_in_process_law(std::string_view name) {
  std::lock_guard lock(table_mutex());
  const auto it = by_name().find(name);
  if (it == by_name().end()) return nullptr;
  return PluginHandle(it->second, &*it->second->plugin);
}

std::vector<PluginHandle> in_process_laws() {
  std::lock_guard lock(table_mutex());
  std::vector<PluginHandle> out;
  for (const auto& [name, e] : by_name())
    out.emplace_back(e, &*e->plugin);
  return out;
}

bool is_in_process(const Plugin& plugin) {
  return std::any_of(slots().begin(), slots().end(), [&](const std::atomic<const Entry*>& s) {
    const Entry* e = s.load();
    return e != nullptr && &e->manifest == &plugin.manifest();
  });
}

} // namespace millsim
