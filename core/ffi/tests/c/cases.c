/*
 * cases.c: the closed-loop cases (see cases.h). Every strategy of the C API, plain and
 * guarded, on both scenarios; FOAIC from precomputed coefficients; bumpless retuning; the
 * three-axis Cartesian form (axes x, y, z on plane, sine, plane).
 */
#include "cases.h"

#include <stdbool.h>
#include <string.h>

#include "loop1d.h"

static unsigned failures;

/* Counts a failed API call and prints it. */
static bool ok(FoaicError e, const char *what) {
    if (e.code == FOAIC_CODE_OK) {
        return true;
    }
    char line[160] = "FAIL ";
    size_t n = strlen(line);
    for (const char *p = what; *p && n < 100; p++) line[n++] = *p;
    line[n++] = ':';
    line[n++] = ' ';
    for (size_t i = 0; i < e.field_len && n < 150; i++) line[n++] = e.field[i];
    line[n++] = '\n';
    line[n] = '\0';
    cases_print(line);
    failures++;
    return false;
}

static char *append(char *p, const char *s) {
    while (*s) *p++ = *s++;
    return p;
}

void cases_format_result(char *buf, const char *strategy, const char *scenario, uint64_t checksum) {
    char *p = append(buf, "RESULT ");
    p = append(p, strategy);
    *p++ = ' ';
    p = append(p, scenario);
    p = append(p, " checksum=0x");
    for (int i = 15; i >= 0; i--) {
        *p++ = "0123456789abcdef"[(checksum >> (4 * i)) & 0xf];
    }
    *p++ = '\n';
    *p = '\0';
}

static void emit(const char *strategy, const LoopScenario *s, uint64_t checksum) {
    char line[128];
    cases_format_result(line, strategy, s->name, checksum);
    cases_print(line);
}

/* run_<fn>(controller, scenario): the loop for one controller type, calling its step directly
 * (a `bl` the firmware's instruction counter finds). The state starts at the desired force
 * (`_initial_state`, as tests/loop1d's `initial_state(f_r)`); the retuned runs below start from
 * `_reset` instead, whose commands are the same. */
#define DEFINE_RUN(fn, T)                                                                   \
    static uint64_t run_##fn(const T *c, const LoopScenario *s) {                             \
        static T##State st;                                                                   \
        FoaicCommand cmd;                                                                     \
        if (!ok(foaic_##fn##_initial_state(c, s->f_r, &st), #fn "_initial_state") ||          \
            !ok(foaic_##fn##_initial_command(c, s->f_r, &cmd), #fn "_initial_command")) {     \
            return 0;                                                                         \
        }                                                                                     \
        float x = cmd.x_d;                                                                    \
        LoopChecksum sum = loop_checksum_new();                                               \
        for (uint32_t k = 0; k < LOOP_STEPS; k++) {                                           \
            float f_e = loop_force(s, k, x);                                                  \
            loop_checksum_push(&sum, f_e);                                                    \
            FoaicSample sample = {f_e, x, s->f_r};                                            \
            if (!ok(foaic_##fn##_step(c, &st, sample, &cmd), #fn "_step")) return 0;          \
            x = cmd.x_d;                                                                      \
        }                                                                                     \
        return sum.value;                                                                     \
    }

DEFINE_RUN(cic, FoaicCic)
DEFINE_RUN(cic_guarded, FoaicCicGuarded)
DEFINE_RUN(aic, FoaicAic)
DEFINE_RUN(aic_guarded, FoaicAicGuarded)
DEFINE_RUN(vic, FoaicVic)
DEFINE_RUN(vic_guarded, FoaicVicGuarded)
DEFINE_RUN(foaic, FoaicFoaic)
DEFINE_RUN(foaic_guarded, FoaicFoaicGuarded)
DEFINE_RUN(foaic_meas, FoaicFoaicMeas)
DEFINE_RUN(foaic_meas_guarded, FoaicFoaicMeasGuarded)

/* The first controller until half-way, then a bumpless retune to the second (with the last
 * force error f_r - f_e), as examples/reference_checksums.rs does. */
#define DEFINE_RETUNED_RUN(fn, T)                                                           \
    static uint64_t run_retuned_##fn(const T *first, const T *then, const LoopScenario *s) {  \
        static T##State st;                                                                   \
        FoaicCommand cmd;                                                                     \
        if (!ok(foaic_##fn##_reset(&st), #fn "_reset") ||                                     \
            !ok(foaic_##fn##_initial_command(first, s->f_r, &cmd), #fn "_initial_command")) { \
            return 0;                                                                         \
        }                                                                                     \
        float x = cmd.x_d;                                                                    \
        float last_df = 0.0f;                                                                 \
        LoopChecksum sum = loop_checksum_new();                                               \
        for (uint32_t k = 0; k < LOOP_STEPS; k++) {                                           \
            float f_e = loop_force(s, k, x);                                                  \
            loop_checksum_push(&sum, f_e);                                                    \
            if (k == LOOP_STEPS / 2 &&                                                        \
                !ok(foaic_##fn##_retune(first, then, &st, last_df), #fn "_retune")) {         \
                return 0;                                                                     \
            }                                                                                 \
            FoaicSample sample = {f_e, x, s->f_r};                                            \
            if (!ok(foaic_##fn##_step(k < LOOP_STEPS / 2 ? first : then, &st, sample, &cmd),  \
                    #fn "_step")) {                                                           \
                return 0;                                                                     \
            }                                                                                 \
            last_df = sample.f_r - sample.f_e;                                                \
            x = cmd.x_d;                                                                      \
        }                                                                                     \
        return sum.value;                                                                     \
    }

DEFINE_RETUNED_RUN(foaic, FoaicFoaic)
DEFINE_RETUNED_RUN(foaic_meas, FoaicFoaicMeas)

/* The same behind the guard: the guarded retune takes the force error from the guard's state
 * (after the shaping's ramp), as the core's Guarded::retune does. */
#define DEFINE_GUARDED_RETUNED_RUN(fn, T)                                                   \
    static uint64_t run_retuned_##fn(const T *first, const T *then, const LoopScenario *s) {  \
        static T##State st;                                                                   \
        FoaicCommand cmd;                                                                     \
        if (!ok(foaic_##fn##_reset(&st), #fn "_reset") ||                                     \
            !ok(foaic_##fn##_initial_command(first, s->f_r, &cmd), #fn "_initial_command")) { \
            return 0;                                                                         \
        }                                                                                     \
        float x = cmd.x_d;                                                                    \
        LoopChecksum sum = loop_checksum_new();                                               \
        for (uint32_t k = 0; k < LOOP_STEPS; k++) {                                           \
            float f_e = loop_force(s, k, x);                                                  \
            loop_checksum_push(&sum, f_e);                                                    \
            if (k == LOOP_STEPS / 2 && !ok(foaic_##fn##_retune(first, then, &st), #fn "_retune")) { \
                return 0;                                                                     \
            }                                                                                 \
            FoaicSample sample = {f_e, x, s->f_r};                                            \
            if (!ok(foaic_##fn##_step(k < LOOP_STEPS / 2 ? first : then, &st, sample, &cmd),  \
                    #fn "_step")) {                                                           \
                return 0;                                                                     \
            }                                                                                 \
            x = cmd.x_d;                                                                      \
        }                                                                                     \
        return sum.value;                                                                     \
    }

DEFINE_GUARDED_RETUNED_RUN(foaic_guarded, FoaicFoaicGuarded)
DEFINE_GUARDED_RETUNED_RUN(foaic_meas_guarded, FoaicFoaicMeasGuarded)

/* Three axes at once, axis i on scenario axes[i]: one checksum per axis. */
#define DEFINE_CARTESIAN_RUN(fn, T)                                                         \
    static void run_##fn(const T *c, const LoopScenario *const axes[3], uint64_t out[3]) {    \
        static T##State st;                                                                   \
        FoaicCommand cmd[3];                                                                  \
        float f_r[3] = {axes[0]->f_r, axes[1]->f_r, axes[2]->f_r};                            \
        out[0] = out[1] = out[2] = 0;                                                         \
        if (!ok(foaic_##fn##_initial_state(c, f_r, &st), #fn "_initial_state") ||            \
            !ok(foaic_##fn##_initial_command(c, f_r, cmd), #fn "_initial_command")) {         \
            return;                                                                           \
        }                                                                                     \
        float x[3] = {cmd[0].x_d, cmd[1].x_d, cmd[2].x_d};                                    \
        LoopChecksum sum[3] = {loop_checksum_new(), loop_checksum_new(), loop_checksum_new()}; \
        for (uint32_t k = 0; k < LOOP_STEPS; k++) {                                           \
            FoaicSample samples[3];                                                           \
            for (int i = 0; i < 3; i++) {                                                     \
                float f_e = loop_force(axes[i], k, x[i]);                                     \
                loop_checksum_push(&sum[i], f_e);                                             \
                samples[i] = (FoaicSample){f_e, x[i], f_r[i]};                                \
            }                                                                                 \
            if (!ok(foaic_##fn##_step(c, &st, samples, cmd), #fn "_step")) return;            \
            for (int i = 0; i < 3; i++) x[i] = cmd[i].x_d;                                    \
        }                                                                                     \
        for (int i = 0; i < 3; i++) out[i] = sum[i].value;                                    \
    }

DEFINE_CARTESIAN_RUN(cic_cartesian3, FoaicCicCartesian3)
DEFINE_CARTESIAN_RUN(aic_cartesian3, FoaicAicCartesian3)
DEFINE_CARTESIAN_RUN(vic_cartesian3, FoaicVicCartesian3)
DEFINE_CARTESIAN_RUN(foaic_cartesian3, FoaicFoaicCartesian3)
DEFINE_CARTESIAN_RUN(foaic_guarded_cartesian3, FoaicFoaicGuardedCartesian3)
DEFINE_CARTESIAN_RUN(foaic_meas_cartesian3, FoaicFoaicMeasCartesian3)

/* Emits the three axes of a Cartesian run as `<name>-x|y|z <axis scenario>`. */
static void emit_axes(const char *name, const LoopScenario *const axes[3], const uint64_t sums[3]) {
    static const char *suffix[3] = {"-x", "-y", "-z"};
    for (int i = 0; i < 3; i++) {
        char strategy[64];
        size_t n = strlen(name);
        memcpy(strategy, name, n);
        memcpy(strategy + n, suffix[i], 3);
        emit(strategy, axes[i], sums[i]);
    }
}

/* Runs case `name` on scenario s: the phase marker, then the loop. */
#define CASE(strategy, s, call)              \
    do {                                     \
        cases_phase(strategy, (s)->name);    \
        emit(strategy, s, call);             \
    } while (0)

unsigned cases_run_all(void) {
    failures = 0;
    static FoaicCic cic;
    static FoaicCicGuarded cic_g;
    static FoaicAic aic;
    static FoaicAicGuarded aic_g;
    static FoaicVic vic;
    static FoaicVicGuarded vic_g;
    static FoaicFoaic foaic, foaic_other, foaic_pre, foaic_plane, foaic_sine;
    static FoaicFoaicGuarded foaic_g, foaic_g_plane, foaic_g_sine, foaic_sup, foaic_sup_other;
    static FoaicFoaicMeas meas, meas_other, meas_plane, meas_sine;
    static FoaicFoaicMeasGuarded meas_g, meas_sup, meas_sup_other;
    const FoaicCicConfig cic_config = foaic_paper_cic();
    const FoaicAicConfig aic_config = foaic_paper_aic();
    const FoaicVicConfig vic_config = foaic_paper_vic();
    const FoaicGuardConfig guard = foaic_paper_guard();
    /* The supervised case of tests/loop1d: the paper's supervision with set-point shaping. */
    FoaicGuardConfig supervised = guard;
    supervised.shaping_enabled = 1;
    supervised.shaping = foaic_paper_shaping();
    bool built = ok(foaic_cic_new(&cic, &cic_config), "cic_new") &&
                 ok(foaic_cic_guarded_new(&cic_g, &cic_config, &guard), "cic_guarded_new") &&
                 ok(foaic_aic_new(&aic, &aic_config), "aic_new") &&
                 ok(foaic_aic_guarded_new(&aic_g, &aic_config, &guard), "aic_guarded_new") &&
                 ok(foaic_vic_new(&vic, &vic_config), "vic_new") &&
                 ok(foaic_vic_guarded_new(&vic_g, &vic_config, &guard), "vic_guarded_new");
    if (!built) return failures;

    for (int i = 0; i < 2; i++) {
        const LoopScenario *s = &LOOP_SCENARIOS[i];
        FoaicFoaicConfig own, other;
        if (!ok(foaic_paper_foaic(s->gains, &own), "paper_foaic") ||
            !ok(foaic_paper_foaic(loop_other_gains(s), &other), "paper_foaic") ||
            !ok(foaic_foaic_new(&foaic, &own), "foaic_new") ||
            !ok(foaic_foaic_new(&foaic_other, &other), "foaic_new") ||
            !ok(foaic_foaic_guarded_new(&foaic_g, &own, &guard), "foaic_guarded_new") ||
            !ok(foaic_foaic_guarded_new(&foaic_sup, &own, &supervised), "foaic_guarded_new supervised") ||
            !ok(foaic_foaic_meas_new(&meas, &own), "foaic_meas_new") ||
            !ok(foaic_foaic_meas_new(&meas_other, &other), "foaic_meas_new") ||
            !ok(foaic_foaic_guarded_new(&foaic_sup_other, &other, &supervised), "foaic_guarded_new supervised") ||
            !ok(foaic_foaic_meas_guarded_new(&meas_g, &own, &guard), "foaic_meas_guarded_new") ||
            !ok(foaic_foaic_meas_guarded_new(&meas_sup, &own, &supervised), "foaic_meas_guarded_new supervised") ||
            !ok(foaic_foaic_meas_guarded_new(&meas_sup_other, &other, &supervised),
                "foaic_meas_guarded_new supervised")) {
            return failures;
        }
        CASE("cic", s, run_cic(&cic, s));
        CASE("cic-guarded", s, run_cic_guarded(&cic_g, s));
        CASE("aic", s, run_aic(&aic, s));
        CASE("aic-guarded", s, run_aic_guarded(&aic_g, s));
        CASE("vic", s, run_vic(&vic, s));
        CASE("vic-guarded", s, run_vic_guarded(&vic_g, s));
        CASE("foaic", s, run_foaic(&foaic, s));
        CASE("foaic-guarded", s, run_foaic_guarded(&foaic_g, s));
        CASE("foaic-supervised", s, run_foaic_guarded(&foaic_sup, s));
        CASE("foaic-meas", s, run_foaic_meas(&meas, s));
        CASE("foaic-meas-guarded", s, run_foaic_meas_guarded(&meas_g, s));
        CASE("foaic-retuned", s, run_retuned_foaic(&foaic_other, &foaic, s));
        CASE("foaic-meas-retuned", s, run_retuned_foaic_meas(&meas_other, &meas, s));
        CASE("foaic-supervised-retuned", s, run_retuned_foaic_guarded(&foaic_sup_other, &foaic_sup, s));
        CASE("foaic-meas-supervised-retuned", s, run_retuned_foaic_meas_guarded(&meas_sup_other, &meas_sup, s));
        /* The design-off-target path: the same controller from precomputed coefficients. */
        const FoaicFoaicCoefficients *pre = cases_precomputed(s->gains);
        if (pre == NULL) {
            cases_print("FAIL no precomputed coefficients\n");
            failures++;
        } else if (ok(foaic_foaic_from_coefficients(&foaic_pre, pre), "foaic_from_coefficients")) {
            CASE("foaic-precomputed", s, run_foaic(&foaic_pre, s));
        }
    }

    /* Cartesian: axes x, y, z on plane, sine, plane, each FOAIC with its surface's gains. */
    const LoopScenario *const axes[3] = {&LOOP_SCENARIOS[0], &LOOP_SCENARIOS[1], &LOOP_SCENARIOS[0]};
    FoaicFoaicConfig plane, sine;
    if (!ok(foaic_paper_foaic(FOAIC_PAPER_PLANE, &plane), "paper_foaic") ||
        !ok(foaic_paper_foaic(FOAIC_PAPER_SINE, &sine), "paper_foaic") ||
        !ok(foaic_foaic_new(&foaic_plane, &plane), "foaic_new") ||
        !ok(foaic_foaic_new(&foaic_sine, &sine), "foaic_new") ||
        !ok(foaic_foaic_guarded_new(&foaic_g_plane, &plane, &guard), "foaic_guarded_new") ||
        !ok(foaic_foaic_guarded_new(&foaic_g_sine, &sine, &guard), "foaic_guarded_new") ||
        !ok(foaic_foaic_meas_new(&meas_plane, &plane), "foaic_meas_new") ||
        !ok(foaic_foaic_meas_new(&meas_sine, &sine), "foaic_meas_new")) {
        return failures;
    }
    uint64_t sums[3];
    static FoaicCicCartesian3 cic3;
    static FoaicAicCartesian3 aic3;
    static FoaicVicCartesian3 vic3;
    static FoaicFoaicCartesian3 foaic3;
    static FoaicFoaicGuardedCartesian3 foaic_g3;
    static FoaicFoaicMeasCartesian3 meas3;
    if (ok(foaic_cic_cartesian3_new(&cic3, &cic, &cic, &cic), "cic_cartesian3_new")) {
        cases_phase("cic-cartesian3", "xyz");
        run_cic_cartesian3(&cic3, axes, sums);
        emit_axes("cic-cartesian3", axes, sums);
    }
    if (ok(foaic_aic_cartesian3_new(&aic3, &aic, &aic, &aic), "aic_cartesian3_new")) {
        cases_phase("aic-cartesian3", "xyz");
        run_aic_cartesian3(&aic3, axes, sums);
        emit_axes("aic-cartesian3", axes, sums);
    }
    if (ok(foaic_vic_cartesian3_new(&vic3, &vic, &vic, &vic), "vic_cartesian3_new")) {
        cases_phase("vic-cartesian3", "xyz");
        run_vic_cartesian3(&vic3, axes, sums);
        emit_axes("vic-cartesian3", axes, sums);
    }
    if (ok(foaic_foaic_cartesian3_new(&foaic3, &foaic_plane, &foaic_sine, &foaic_plane), "foaic_cartesian3_new")) {
        cases_phase("foaic-cartesian3", "xyz");
        run_foaic_cartesian3(&foaic3, axes, sums);
        emit_axes("foaic-cartesian3", axes, sums);
    }
    if (ok(foaic_foaic_guarded_cartesian3_new(&foaic_g3, &foaic_g_plane, &foaic_g_sine, &foaic_g_plane),
           "foaic_guarded_cartesian3_new")) {
        cases_phase("foaic-guarded-cartesian3", "xyz");
        run_foaic_guarded_cartesian3(&foaic_g3, axes, sums);
        emit_axes("foaic-guarded-cartesian3", axes, sums);
    }
    if (ok(foaic_foaic_meas_cartesian3_new(&meas3, &meas_plane, &meas_sine, &meas_plane),
           "foaic_meas_cartesian3_new")) {
        cases_phase("foaic-meas-cartesian3", "xyz");
        run_foaic_meas_cartesian3(&meas3, axes, sums);
        emit_axes("foaic-meas-cartesian3", axes, sums);
    }
    return failures;
}
