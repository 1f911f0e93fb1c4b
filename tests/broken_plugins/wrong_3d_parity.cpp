// A law whose 3D shear spring is declared with parity +1: the vector of i relative to j
// changes sign when i and j swap, so `millsim plugin test` must fail its 3D swap check (the
// mistake of copying the 2D parity of the spring's component along t).
#include "tiny_law.hpp"

#include <millsim/sdk_contact.hpp>

struct Wrong3dParity : TinyLaw {
  static constexpr const char* name = "wrong_3d_parity";
  static constexpr millsim_history_spec_3d history_3d[] = {
      {"shear_displacement", "m", +1, MILLSIM_HISTORY_TANGENT_VECTOR}, // should be -1
  };
  static void force_3d(const Prepared& p, const millsim::sdk::ContactInput3d& c, double* history,
                       millsim::sdk::ContactOutput3d& out) noexcept {
    out.force_normal = p.k_n * c.overlap;
    millsim::sdk::Vec3 xi = millsim::sdk::Vec3::load(history);
    millsim::sdk::coulomb_spring_dashpot_3d(0.75 * p.k_n, 0.0, 0.5 * out.force_normal, c, xi, out);
    xi.store(history);
  }
};

MILLSIM_CONTACT_LAW(Wrong3dParity)
