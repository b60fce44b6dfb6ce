// How long a liquid bridge lives, and how a particle's mobile liquid is shared among its bridges.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dictionary.hpp"

namespace pendular::transfer {

/// Two rules of the bridge models B2 and C that the study's equations leave open, chosen once
/// per run (each model instance holds its rules; the transfer pass turns them into compile-time
/// constants of its loops, so a rule costs nothing in the pairs it does not concern).
///
/// **Lifetime** (case key liquid.bridgeLifetime):
///  - `lian` (default): the bridge ruptures at the first step at which
///    s_c > max(s_r(V_b), h_i + h_j), with the rupture distance s_r = (1 + θ_c/2) V_b^{1/3}
///    (Eq. 17, after Lian et al. 1993) and the films at the start of the step. This is what a
///    real pendular bridge does: it stretches to a separation of the order of the cube root of
///    its volume. The h_i + h_j term keeps a model-C bridge that is still nearly empty from
///    breaking where it formed. With thin films (ε = 2.6·10⁻⁶) s_r ≈ (φ_mobile L_p,0)^{1/3}
///    ≈ 0.007 d_p is three orders of magnitude beyond the films' reach 2 h_0, so a bridge
///    outlives its contact by about s_r/v_n.
///  - `filmContact`: the bridge ruptures at the first step at which s_c > h_i + h_j (the films
///    at the start of the step, i.e. what the particles carry now, not what they carried when
///    the bridge formed): a bridge lives exactly while the films touch. This is not how a
///    capillary bridge behaves; it is the reading under which the study's thin-film results
///    (Z_b ≈ Z_c, C below A and B2 in the inertial regime, q*_cond of C rising with γ*) are
///    reproduced, while thick films still give Z_b ≫ Z_c (a bridge lives while films of
///    thickness h ≫ δ touch). No bridge then reaches beyond the film-touch range 2 max_i h_i,
///    which is the models' interaction range: the neighbour cut-off needs nothing more. Since
///    a forming bridge draws on the films, a pair that formed within round-off of the reach may
///    find the films too thin at the next step and rupture again; that is the rule taken
///    literally (the liquid goes back by Eq. 16, nothing is lost).
///  Both rules agree on a dry pair (h = 0, V_b = 0): its zero-volume bridge lives exactly while
///  the surfaces touch. Redistribution at rupture (Eq. 16, n_i) is the same for both.
///
/// **Sharing of the mobile liquid** (case key liquid.mobileSharing):
///  - `perBridge` (default; Eqs. 13 and 19–20 as written): each bridge of particle i draws on
///    L_i φ_mobile,i of its own — B2 takes V_b,i = L_i φ_mobile,i/2 at formation, C drives its
///    bridge with L_i φ_mobile,i − V_b. Geometrically φ_mobile,i/2 is the fraction of i's
///    surface in the cap facing j (half-angle arcsin(r_j/(r_i + r_j)), 30° for equal spheres);
///    the caps of equal neighbours in contact do not overlap (their centres are at least 60°
///    apart seen from i), so this reading is the geometric one. A particle with Z bridges then
///    commits Z φ_mobile L_i to them.
///  - `sharedAmongBridges`: particle i's mobile liquid is shared by the n_b,i bridges it holds
///    in the step (after the step's ruptures and formations, empty new bridges included): the
///    term L_i φ_mobile,i becomes L_i φ_mobile,i / n_b,i — in C's Eqs. 19–20 and in B2's Eq. 13
///    (V_b,i = L_i φ_mobile,i / (2 n_b,i) at formation; the key means the same for both bridge
///    models). For n_b,i = 1 (a binary collision, the ends of a chain) both readings are the
///    same, bit for bit. In a frozen random bed with Z ≈ 6 this divides C's conductance by
///    about Z, the reading under which the study's Table 4 (C/A ≈ 0.067/Z, not the chain's
///    0.067) is reproduced. The liquid moved stays conserved and non-negative: see
///    LiquidTransfer for the stiffness bound it changes.
///
/// **Preset** (case key liquid.rules, optional): both rules at once, by the reading they stand
/// for. `equations` = lian + perBridge (the equations as written, and the defaults);
/// `study2014` = filmContact + sharedAmongBridges (the reading under which the study's sheared
/// and frozen-bed results are reproduced together; docs/bridgeRules.md). An individual key given
/// beside a preset must agree with it, or the case is refused.
///
/// Models without bridges (none, A, B1) do not use the rules. A case may still give the keys
/// (sweeps switch liquid.model and keep the rest of transferProperties), as for the other
/// coefficients of models it does not use; their values are validated for every model.
struct BridgeRules {
    enum class Lifetime : std::uint8_t { lian, filmContact };
    enum class Sharing : std::uint8_t { perBridge, sharedAmongBridges };

    Lifetime lifetime = Lifetime::lian;
    Sharing sharing = Sharing::perBridge;
    /// The liquid.rules preset the rules came from; empty when the case did not name one.
    std::string_view preset;

    static constexpr std::string_view lifetimeKey = "liquid.bridgeLifetime";
    static constexpr std::string_view sharingKey = "liquid.mobileSharing";
    static constexpr std::string_view presetKey = "liquid.rules";

    /// The words of the case keys, default first.
    static std::vector<std::string> lifetimeNames();
    static std::vector<std::string> sharingNames();
    static std::vector<std::string> presetNames();
    static std::string_view name(Lifetime lifetime);
    static std::string_view name(Sharing sharing);

    /// Reads liquid.rules (optional) and liquid.bridgeLifetime (lian, or the preset's) and
    /// liquid.mobileSharing (perBridge, or the preset's); an unknown word is rejected by the
    /// dictionary's getWord, whose message lists the valid ones, and an individual rule that
    /// contradicts the preset by the dictionary's reject.
    static BridgeRules read(const core::Dictionary& dict);

    bool operator==(const BridgeRules&) const = default;
};

}  // namespace pendular::transfer
