// wrapper_test.cpp: the closed-loop cases of the C tests again, through the header-only C++
// wrapper foaic.hpp (its Result construction and its step that cannot fail), printing the
// same RESULT lines; core/ffi/tests/run compares them with the Rust host's reference. Also
// checks the wrapper's error path. Built with -fno-exceptions -fno-rtti.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "../c/loop1d.h"
#include "foaic.hpp"

namespace {

unsigned failures = 0;

void result(const char *strategy, const LoopScenario &s, uint64_t checksum) {
    std::printf("RESULT %s %s checksum=0x%016" PRIx64 "\n", strategy, s.name, checksum);
}

template <typename T>
bool check(const foaic::Result<T> &r, const char *what) {
    if (r) return true;
    std::printf("FAIL %s: %.*s %s\n", what, int(r.error().field().size()), r.error().field().data(),
                r.error().message());
    failures++;
    return false;
}

// The loop of loop1d.h with any single-axis controller of the wrapper; with `then`, a
// bumpless retune (foaic::retune) hands over to it half-way.
template <typename Controller>
uint64_t loop(const Controller &first, const LoopScenario &s, const Controller *then) {
    // Started at the desired force (initial_state); the retuned runs from the reset state (the
    // default constructor), whose commands are the same.
    typename Controller::State state;
    if (then == nullptr) {
        auto started = first.initial_state(s.f_r);
        if (!check(started, "initial_state")) return 0;
        state = *started;
    }
    auto initial = first.initial_command(s.f_r);
    if (!check(initial, "initial_command")) return 0;
    float x = initial->x_d;
    float last_df = 0.0f;
    const Controller *active = &first;
    LoopChecksum sum = loop_checksum_new();
    for (uint32_t k = 0; k < LOOP_STEPS; k++) {
        float f_e = loop_force(&s, k, x);
        loop_checksum_push(&sum, f_e);
        if constexpr (std::is_same<Controller, foaic::Axis<FoaicFoaic>>::value ||
                      std::is_same<Controller, foaic::Axis<FoaicFoaicMeas>>::value) {
            if (then != nullptr && k == LOOP_STEPS / 2) {
                if (foaic::Error e = foaic::retune(first, *then, state, last_df)) {
                    std::printf("FAIL retune: %s\n", e.message());
                    failures++;
                }
                active = then;
            }
        } else if constexpr (std::is_same<Controller, foaic::Axis<FoaicFoaicGuarded>>::value ||
                             std::is_same<Controller, foaic::Axis<FoaicFoaicMeasGuarded>>::value) {
            if (then != nullptr && k == LOOP_STEPS / 2) {
                if (foaic::Error e = foaic::retune(first, *then, state)) {
                    std::printf("FAIL guarded retune: %s\n", e.message());
                    failures++;
                }
                active = then;
            }
        }
        foaic::Sample sample{f_e, x, s.f_r};
        x = active->step(state, sample).x_d;
        last_df = sample.f_r - sample.f_e;
    }
    return sum.value;
}

template <typename Controller>
uint64_t run(const Controller &c, const LoopScenario &s) {
    return loop<Controller>(c, s, nullptr);
}

template <typename Controller>
uint64_t run_retuned(const Controller &first, const LoopScenario &s, const Controller &then) {
    return loop<Controller>(first, s, &then);
}

template <typename Single, typename Cartesian>
void run_cartesian(const char *name, const foaic::Result<Cartesian> &c) {
    if (!check(c, name)) return;
    const LoopScenario *axes[3] = {&LOOP_SCENARIOS[0], &LOOP_SCENARIOS[1], &LOOP_SCENARIOS[0]};
    auto started = c->initial_state({axes[0]->f_r, axes[1]->f_r, axes[2]->f_r});
    if (!check(started, "cartesian initial_state")) return;
    typename Cartesian::State state = *started;
    auto initial = c->initial_command({axes[0]->f_r, axes[1]->f_r, axes[2]->f_r});
    if (!check(initial, "cartesian initial_command")) return;
    float x[3] = {(*initial)[0].x_d, (*initial)[1].x_d, (*initial)[2].x_d};
    LoopChecksum sum[3] = {loop_checksum_new(), loop_checksum_new(), loop_checksum_new()};
    for (uint32_t k = 0; k < LOOP_STEPS; k++) {
        std::array<foaic::Sample, 3> samples;
        for (int i = 0; i < 3; i++) {
            float f_e = loop_force(axes[i], k, x[i]);
            loop_checksum_push(&sum[i], f_e);
            samples[i] = foaic::Sample{f_e, x[i], axes[i]->f_r};
        }
        auto commands = c->step(state, samples);
        for (int i = 0; i < 3; i++) x[i] = commands[i].x_d;
    }
    const char *suffix[3] = {"-x", "-y", "-z"};
    for (int i = 0; i < 3; i++) {
        char strategy[64];
        std::snprintf(strategy, sizeof strategy, "%s%s", name, suffix[i]);
        result(strategy, *axes[i], sum[i].value);
    }
}

void errors() {
    foaic::FoaicConfig config = foaic::paper::foaic(FOAIC_PAPER_PLANE).value();
    config.fopid.omega_h = 1e5f;
    auto bad = foaic::Foaic::create(config);
    bool ok = !bad && bad.error().code() == FOAIC_CODE_ABOVE_NYQUIST && bad.error().field() == "omega_h";
    auto bad_surface = foaic::paper::foaic(7);
    ok = ok && !bad_surface && bad_surface.error().field() == "surface";
    auto good = foaic::Foaic::create(foaic::paper::foaic(FOAIC_PAPER_PLANE).value());
    auto nan_force = good->initial_command(NAN);
    ok = ok && good && !nan_force && nan_force.error().code() == FOAIC_CODE_NON_FINITE;
    auto nan_start = good->initial_state(NAN);
    ok = ok && !nan_start && nan_start.error().code() == FOAIC_CODE_NON_FINITE &&
         nan_start.error().field() == "f_r";
    // The supervision through the wrapper: a bad shaping flag names its field; a missed
    // sample coasts and says so; the supervisor's mode reaches the status.
    foaic::GuardConfig guard = foaic::paper::guard();
    guard.shaping_enabled = 7;
    auto bad_guard = foaic::FoaicGuarded::create(foaic::paper::foaic(FOAIC_PAPER_PLANE).value(), guard);
    ok = ok && !bad_guard && bad_guard.error().code() == FOAIC_CODE_OUT_OF_RANGE &&
         bad_guard.error().field() == "shaping_enabled";
    guard.shaping_enabled = 1;
    guard.shaping = foaic::paper::shaping();
    auto guarded = foaic::FoaicGuarded::create(foaic::paper::foaic(FOAIC_PAPER_PLANE).value(), guard);
    if (guarded) {
        foaic::StateOf<FoaicFoaicGuarded> st;
        foaic::Command c = guarded->step(st, foaic::Sample{1.0f, 0.3f, 12.0f});
        ok = ok && c.status.mode == FOAIC_MODE_CONTACT;
        c = foaic::missed(*guarded, st);
        ok = ok && c.status.rejection == FOAIC_REJECTION_MISSED && c.status.mode == FOAIC_MODE_CONTACT;
        for (unsigned i = 1; i < foaic::paper::missed().retract_after; i++) c = foaic::missed(*guarded, st);
        ok = ok && c.status.mode == FOAIC_MODE_FAULTED && c.status.safe_state;
        foaic::Supervisor sup = foaic::supervisor(st);
        ok = ok && sup.mode == FOAIC_MODE_FAULTED && sup.fault == FOAIC_FAULT_MISSED_SAMPLES && sup.safe_state &&
             sup.bias == 0.0f;
        st.reset();
        ok = ok && foaic::supervisor(st).fault == FOAIC_FAULT_NONE && !foaic::supervisor(st).safe_state;
        auto three = foaic::FoaicGuardedCartesian3::create(*guarded, *guarded, *guarded);
        if (three) {
            foaic::StateOf<FoaicFoaicGuardedCartesian3> st3;
            auto cs = foaic::missed(*three, st3);
            ok = ok && cs[1].status.rejection == FOAIC_REJECTION_MISSED;
            std::array<foaic::Supervisor, 3> sups = foaic::supervisor(st3);
            ok = ok && sups[0].mode == FOAIC_MODE_APPROACH && sups[2].fault == FOAIC_FAULT_NONE;
        } else {
            ok = false;
        }
    } else {
        ok = false;
    }
    std::printf("%s wrapper errors\n", ok ? "PASS" : "FAIL");
    if (!ok) failures++;
}

}  // namespace

int main() {
    const foaic::GuardConfig guard = foaic::paper::guard();
    for (const LoopScenario &s : LOOP_SCENARIOS) {
        auto own = foaic::paper::foaic(s.gains);
        auto other = foaic::paper::foaic(loop_other_gains(&s));
        if (!check(own, "paper foaic") || !check(other, "paper foaic")) return 1;
        auto cic = foaic::Cic::create(foaic::paper::cic());
        auto cic_g = foaic::CicGuarded::create(foaic::paper::cic(), guard);
        auto aic = foaic::Aic::create(foaic::paper::aic());
        auto aic_g = foaic::AicGuarded::create(foaic::paper::aic(), guard);
        auto vic = foaic::Vic::create(foaic::paper::vic());
        auto vic_g = foaic::VicGuarded::create(foaic::paper::vic(), guard);
        auto foaic_ = foaic::Foaic::create(*own);
        auto foaic_other = foaic::Foaic::create(*other);
        auto foaic_g = foaic::FoaicGuarded::create(*own, guard);
        auto meas = foaic::FoaicMeas::create(*own);
        auto meas_other = foaic::FoaicMeas::create(*other);
        auto meas_g = foaic::FoaicMeasGuarded::create(*own, guard);
        // The supervised case of tests/loop1d: the paper's supervision with set-point shaping.
        foaic::GuardConfig supervised = guard;
        supervised.shaping_enabled = 1;
        supervised.shaping = foaic::paper::shaping();
        auto sup = foaic::FoaicGuarded::create(*own, supervised);
        auto sup_other = foaic::FoaicGuarded::create(*other, supervised);
        auto meas_sup = foaic::FoaicMeasGuarded::create(*own, supervised);
        auto meas_sup_other = foaic::FoaicMeasGuarded::create(*other, supervised);
        if (check(cic, "cic")) result("cic", s, run(*cic, s));
        if (check(cic_g, "cic-guarded")) result("cic-guarded", s, run(*cic_g, s));
        if (check(aic, "aic")) result("aic", s, run(*aic, s));
        if (check(aic_g, "aic-guarded")) result("aic-guarded", s, run(*aic_g, s));
        if (check(vic, "vic")) result("vic", s, run(*vic, s));
        if (check(vic_g, "vic-guarded")) result("vic-guarded", s, run(*vic_g, s));
        if (check(foaic_, "foaic")) result("foaic", s, run(*foaic_, s));
        if (check(foaic_g, "foaic-guarded")) result("foaic-guarded", s, run(*foaic_g, s));
        if (check(meas, "foaic-meas")) result("foaic-meas", s, run(*meas, s));
        if (check(meas_g, "foaic-meas-guarded")) result("foaic-meas-guarded", s, run(*meas_g, s));
        if (check(foaic_other, "foaic other")) result("foaic-retuned", s, run_retuned(*foaic_other, s, *foaic_));
        if (check(meas_other, "meas other")) result("foaic-meas-retuned", s, run_retuned(*meas_other, s, *meas));
        if (check(sup, "supervised") && check(sup_other, "supervised other")) {
            result("foaic-supervised-retuned", s, run_retuned(*sup_other, s, *sup));
        }
        if (check(meas_sup, "meas supervised") && check(meas_sup_other, "meas supervised other")) {
            result("foaic-meas-supervised-retuned", s, run_retuned(*meas_sup_other, s, *meas_sup));
        }
        auto pre = foaic::Foaic::from_coefficients(foaic::Foaic::coefficients(*foaic_));
        if (check(pre, "foaic-precomputed")) result("foaic-precomputed", s, run(*pre, s));
    }
    auto plane = foaic::Foaic::create(foaic::paper::foaic(FOAIC_PAPER_PLANE).value());
    auto sine = foaic::Foaic::create(foaic::paper::foaic(FOAIC_PAPER_SINE).value());
    if (check(plane, "plane") && check(sine, "sine")) {
        run_cartesian<foaic::Foaic>("foaic-cartesian3", foaic::FoaicCartesian3::create(*plane, *sine, *plane));
    }
    auto cic = foaic::Cic::create(foaic::paper::cic());
    if (check(cic, "cic")) {
        run_cartesian<foaic::Cic>("cic-cartesian3", foaic::CicCartesian3::create(*cic, *cic, *cic));
    }
    errors();
    std::printf("DONE failures=%u\n", failures);
    return failures == 0 ? 0 : 1;
}
