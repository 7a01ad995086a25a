/*
 * errors.c: every error path of the C API, from C. Each EXPECT states the call, the code it
 * must return and the field (or parameter) it must name; a miss prints FAIL and makes
 * `host_test errors` exit with status 1.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "foaic.h"

static unsigned checks, misses;

static void expect(FoaicError e, FoaicCode code, const char *field, const char *call, int line) {
    checks++;
    size_t n = strlen(field);
    bool field_ok = code == FOAIC_CODE_OK ? (e.field == NULL && e.field_len == 0)
                                          : (e.field_len == n && memcmp(e.field, field, n) == 0);
    if (e.code != code || !field_ok) {
        misses++;
        printf("FAIL line %d: %s gave code %d (%s) field '%.*s', expected code %d field '%s'\n", line,
               call, (int)e.code, foaic_code_message(e.code), (int)e.field_len,
               e.field ? e.field : "", (int)code, field);
    }
}
#define EXPECT(call, code, field) expect((call), (code), (field), #call, __LINE__)
#define EXPECT_OK(call) expect((call), FOAIC_CODE_OK, "", #call, __LINE__)
#define CHECK(cond)                                                        \
    do {                                                                   \
        checks++;                                                          \
        if (!(cond)) {                                                     \
            misses++;                                                      \
            printf("FAIL line %d: %s\n", __LINE__, #cond);                 \
        }                                                                  \
    } while (0)

/* A pointer one byte past an aligned object: deliberately misaligned (only passed, never
 * dereferenced by this program). */
#define MISALIGNED(T, obj) ((T *)(void *)((uintptr_t)(void *)(obj) + 1))

static const FoaicSample SAMPLE = {1.0f, 0.3f, 12.0f};

static void pointers(void) {
    static FoaicFoaic c, c2, never_c; /* never_c: zero-initialised, never constructed */
    static FoaicFoaicState st;
    static FoaicFoaicCartesian3 c3;
    static FoaicFoaicCartesian3State st3;
    static unsigned char raw[FOAIC_FOAIC_SIZE + 8];
    FoaicFoaicConfig cfg;
    FoaicGuardConfig guard = foaic_paper_guard();
    FoaicCommand cmd, cmds[3];
    FoaicSample samples[3] = {SAMPLE, SAMPLE, SAMPLE};
    float f_r[3] = {12.0f, 12.0f, 12.0f};
    FoaicFoaicCoefficients co;

    /* Use before construction: zero-initialised storage is not a controller. */
    EXPECT(foaic_foaic_step(&c, &st, SAMPLE, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT(foaic_foaic_initial_command(&c, 12.0f, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT(foaic_foaic_coefficients(&c, &co), FOAIC_CODE_NOT_CONSTRUCTED, "controller");

    EXPECT(foaic_paper_foaic(FOAIC_PAPER_PLANE, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_paper_fopid(FOAIC_PAPER_PLANE, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_paper_foaic(9, &cfg), FOAIC_CODE_OUT_OF_RANGE, "surface");
    FoaicFopidConfig fopid;
    EXPECT(foaic_paper_fopid(4, &fopid), FOAIC_CODE_OUT_OF_RANGE, "surface");
    EXPECT_OK(foaic_paper_fopid(FOAIC_PAPER_COMPLEX, &fopid));
    CHECK(fopid.kp == 0.96f && fopid.ki == 0.3f && fopid.lambda == 0.6f);
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_INCLINE, &cfg));
    CHECK(cfg.fopid.kp == 0.95f);
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_PLANE, &cfg));

    EXPECT(foaic_foaic_new(NULL, &cfg), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_foaic_new(&c, NULL), FOAIC_CODE_NULL_POINTER, "config");
    EXPECT(foaic_foaic_new(MISALIGNED(FoaicFoaic, raw), &cfg), FOAIC_CODE_MISALIGNED, "out");
    EXPECT(foaic_foaic_guarded_new(NULL, &cfg, &guard), FOAIC_CODE_NULL_POINTER, "out");
    static FoaicFoaicGuarded g;
    EXPECT(foaic_foaic_guarded_new(&g, &cfg, NULL), FOAIC_CODE_NULL_POINTER, "guard");
    EXPECT(foaic_foaic_guarded_new(&g, NULL, &guard), FOAIC_CODE_NULL_POINTER, "config");
    EXPECT_OK(foaic_foaic_new(&c, &cfg));
    EXPECT(foaic_foaic_step(&c, &st, SAMPLE, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT(foaic_foaic_reset(NULL), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_reset(MISALIGNED(FoaicFoaicState, raw)), FOAIC_CODE_MISALIGNED, "state");
    EXPECT_OK(foaic_foaic_reset(&st));
    EXPECT(foaic_foaic_step(NULL, &st, SAMPLE, &cmd), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT(foaic_foaic_step(&c, NULL, SAMPLE, &cmd), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_step(&c, &st, SAMPLE, NULL), FOAIC_CODE_NULL_POINTER, "command");
    EXPECT(foaic_foaic_step(MISALIGNED(const FoaicFoaic, &c), &st, SAMPLE, &cmd), FOAIC_CODE_MISALIGNED,
           "controller");
    EXPECT(foaic_foaic_step(&c, &st, SAMPLE, MISALIGNED(FoaicCommand, &cmds[0])), FOAIC_CODE_MISALIGNED,
           "command");
    /* Several bad pointers: the first in the order controller, state, command is named. */
    EXPECT(foaic_foaic_step(MISALIGNED(const FoaicFoaic, &c), NULL, SAMPLE, NULL), FOAIC_CODE_MISALIGNED,
           "controller");
    EXPECT(foaic_foaic_step(&c, MISALIGNED(FoaicFoaicState, &st), SAMPLE, NULL), FOAIC_CODE_MISALIGNED,
           "state");
    EXPECT(foaic_foaic_step(&c2, &st, SAMPLE, NULL), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    /* Storage of another type: a state passed as the controller, a CIC as a FOAIC. */
    EXPECT(foaic_foaic_step((const FoaicFoaic *)(const void *)&st, &st, SAMPLE, &cmd),
           FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    static FoaicCic cic;
    FoaicCicConfig cic_cfg = foaic_paper_cic();
    EXPECT_OK(foaic_cic_new(&cic, &cic_cfg));
    EXPECT(foaic_foaic_step((const FoaicFoaic *)(const void *)&cic, &st, SAMPLE, &cmd),
           FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT_OK(foaic_foaic_step(&c, &st, SAMPLE, &cmd));
    CHECK(isfinite(cmd.x_d) && cmd.status.rejection == FOAIC_REJECTION_NONE);

    EXPECT(foaic_foaic_initial_command(NULL, 12.0f, &cmd), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT(foaic_foaic_initial_command(&c, 12.0f, NULL), FOAIC_CODE_NULL_POINTER, "command");
    EXPECT(foaic_foaic_initial_command(&c, NAN, &cmd), FOAIC_CODE_NON_FINITE, "f_r");
    EXPECT(foaic_foaic_initial_command(&c, INFINITY, &cmd), FOAIC_CODE_NON_FINITE, "f_r");
    EXPECT_OK(foaic_foaic_initial_command(&c, 12.0f, &cmd));

    /* The start at a desired force: the controller and f_r are checked before the state is
     * written (a failed call leaves a constructed state as it was). */
    static FoaicFoaicState fresh;
    EXPECT(foaic_foaic_initial_state(NULL, 12.0f, &fresh), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT(foaic_foaic_initial_state(&never_c, 12.0f, &fresh), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT(foaic_foaic_initial_state(&c, 12.0f, NULL), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_initial_state(&c, 12.0f, MISALIGNED(FoaicFoaicState, raw)), FOAIC_CODE_MISALIGNED,
           "state");
    EXPECT(foaic_foaic_initial_state(&c, NAN, &fresh), FOAIC_CODE_NON_FINITE, "f_r");
    EXPECT(foaic_foaic_step(&c, &fresh, SAMPLE, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT_OK(foaic_foaic_initial_state(&c, 12.0f, &fresh));
    EXPECT_OK(foaic_foaic_step(&c, &fresh, SAMPLE, &cmd));
    EXPECT(foaic_foaic_initial_state(&c, INFINITY, &fresh), FOAIC_CODE_NON_FINITE, "f_r");
    EXPECT_OK(foaic_foaic_step(&c, &fresh, SAMPLE, &cmd));

    /* A failed construction leaves the storage unconstructed, even over a good object. */
    EXPECT_OK(foaic_foaic_new(&c2, &cfg));
    FoaicFoaicConfig bad = cfg;
    bad.impedance.m = 0.0f;
    EXPECT(foaic_foaic_new(&c2, &bad), FOAIC_CODE_NOT_POSITIVE, "m");
    EXPECT(foaic_foaic_step(&c2, &st, SAMPLE, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "controller");

    /* Coefficients and retune. */
    EXPECT(foaic_foaic_coefficients(NULL, &co), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT(foaic_foaic_coefficients(&c, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT_OK(foaic_foaic_coefficients(&c, &co));
    EXPECT(foaic_foaic_from_coefficients(NULL, &co), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_foaic_from_coefficients(&c2, NULL), FOAIC_CODE_NULL_POINTER, "coefficients");
    EXPECT_OK(foaic_foaic_from_coefficients(&c2, &co));
    EXPECT(foaic_foaic_guarded_from_coefficients(&g, &co, NULL), FOAIC_CODE_NULL_POINTER, "guard");
    EXPECT(foaic_foaic_guarded_from_coefficients(&g, NULL, &guard), FOAIC_CODE_NULL_POINTER, "coefficients");
    EXPECT_OK(foaic_foaic_guarded_from_coefficients(&g, &co, &guard));
    EXPECT(foaic_foaic_retune(NULL, &c2, &st, 0.0f), FOAIC_CODE_NULL_POINTER, "current");
    EXPECT(foaic_foaic_retune(&c, NULL, &st, 0.0f), FOAIC_CODE_NULL_POINTER, "next");
    EXPECT(foaic_foaic_retune(&c, &c2, NULL, 0.0f), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_retune(&c, &c2, &st, NAN), FOAIC_CODE_NON_FINITE, "last_df");
    EXPECT_OK(foaic_foaic_retune(&c, &c2, &st, 0.5f));
    static FoaicFoaicGuardedState gst;
    static FoaicFoaicGuarded never_g; /* zero-initialised: never constructed */
    EXPECT_OK(foaic_foaic_guarded_reset(&gst));
    EXPECT(foaic_foaic_guarded_retune(NULL, &g, &gst), FOAIC_CODE_NULL_POINTER, "current");
    EXPECT(foaic_foaic_guarded_retune(&g, NULL, &gst), FOAIC_CODE_NULL_POINTER, "next");
    EXPECT(foaic_foaic_guarded_retune(&g, &g, NULL), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_guarded_retune(&never_g, &g, &gst), FOAIC_CODE_NOT_CONSTRUCTED, "current");
    EXPECT_OK(foaic_foaic_guarded_retune(&g, &g, &gst));

    /* The missed-sample call. */
    static FoaicFoaicGuardedState never_gst;
    EXPECT(foaic_foaic_guarded_missed(NULL, &gst, &cmd), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT(foaic_foaic_guarded_missed(&never_g, &gst, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT(foaic_foaic_guarded_missed(&g, NULL, &cmd), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_guarded_missed(&g, &never_gst, &cmd), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT(foaic_foaic_guarded_missed(&g, &gst, NULL), FOAIC_CODE_NULL_POINTER, "command");
    EXPECT(foaic_foaic_guarded_missed(&g, &gst, MISALIGNED(FoaicCommand, &cmds[0])), FOAIC_CODE_MISALIGNED,
           "command");
    EXPECT_OK(foaic_foaic_guarded_missed(&g, &gst, &cmd));
    CHECK(cmd.status.rejection == FOAIC_REJECTION_MISSED && cmd.status.mode == FOAIC_MODE_APPROACH);
    EXPECT(foaic_foaic_guarded_initial_state(&never_g, 12.0f, &gst), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT(foaic_foaic_guarded_initial_state(&g, 12.0f, NULL), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_guarded_initial_state(&g, NAN, &gst), FOAIC_CODE_NON_FINITE, "f_r");
    EXPECT_OK(foaic_foaic_guarded_initial_state(&g, 12.0f, &gst));
    EXPECT_OK(foaic_foaic_guarded_step(&g, &gst, SAMPLE, &cmd));
    CHECK(cmd.status.mode == FOAIC_MODE_CONTACT && cmd.status.rejection == FOAIC_REJECTION_NONE);
    static FoaicFoaicGuardedCartesian3 g3;
    static FoaicFoaicGuardedCartesian3State gst3;
    EXPECT(foaic_foaic_guarded_cartesian3_missed(&g3, &gst3, cmds), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT_OK(foaic_foaic_guarded_cartesian3_new(&g3, &g, &g, &g));
    EXPECT(foaic_foaic_guarded_cartesian3_missed(&g3, &gst3, cmds), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT(foaic_foaic_guarded_cartesian3_initial_state(&g3, NULL, &gst3), FOAIC_CODE_NULL_POINTER, "f_r");
    f_r[1] = NAN;
    EXPECT(foaic_foaic_guarded_cartesian3_initial_state(&g3, f_r, &gst3), FOAIC_CODE_NON_FINITE, "f_r");
    f_r[1] = 12.0f;
    EXPECT(foaic_foaic_guarded_cartesian3_initial_state(&g3, f_r, NULL), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT_OK(foaic_foaic_guarded_cartesian3_initial_state(&g3, f_r, &gst3));
    EXPECT_OK(foaic_foaic_guarded_cartesian3_reset(&gst3));
    EXPECT(foaic_foaic_guarded_cartesian3_missed(&g3, &gst3, NULL), FOAIC_CODE_NULL_POINTER, "commands");
    EXPECT_OK(foaic_foaic_guarded_cartesian3_missed(&g3, &gst3, cmds));
    CHECK(cmds[2].status.rejection == FOAIC_REJECTION_MISSED && isfinite(cmds[2].x_d));

    /* Cartesian. */
    EXPECT(foaic_foaic_cartesian3_new(NULL, &c, &c, &c), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_foaic_cartesian3_new(&c3, NULL, &c, &c), FOAIC_CODE_NULL_POINTER, "axis_x");
    static FoaicFoaic never;
    EXPECT(foaic_foaic_cartesian3_new(&c3, &c, &never, &c), FOAIC_CODE_NOT_CONSTRUCTED, "axis_y");
    EXPECT(foaic_foaic_cartesian3_new(&c3, &c, &c, NULL), FOAIC_CODE_NULL_POINTER, "axis_z");
    EXPECT(foaic_foaic_cartesian3_step(&c3, &st3, samples, cmds), FOAIC_CODE_NOT_CONSTRUCTED, "controller");
    EXPECT_OK(foaic_foaic_cartesian3_new(&c3, &c, &c2, &c));
    EXPECT(foaic_foaic_cartesian3_step(&c3, &st3, samples, cmds), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT_OK(foaic_foaic_cartesian3_reset(&st3));
    EXPECT(foaic_foaic_cartesian3_step(&c3, &st3, NULL, cmds), FOAIC_CODE_NULL_POINTER, "samples");
    EXPECT(foaic_foaic_cartesian3_step(&c3, &st3, samples, NULL), FOAIC_CODE_NULL_POINTER, "commands");
    EXPECT_OK(foaic_foaic_cartesian3_step(&c3, &st3, samples, cmds));
    EXPECT(foaic_foaic_cartesian3_initial_command(&c3, NULL, cmds), FOAIC_CODE_NULL_POINTER, "f_r");
    EXPECT(foaic_foaic_cartesian3_initial_command(&c3, f_r, NULL), FOAIC_CODE_NULL_POINTER, "commands");
    f_r[2] = NAN;
    EXPECT(foaic_foaic_cartesian3_initial_command(&c3, f_r, cmds), FOAIC_CODE_NON_FINITE, "f_r");
    f_r[2] = 12.0f;
    EXPECT_OK(foaic_foaic_cartesian3_initial_command(&c3, f_r, cmds));
}

/* Every kind of bad configuration, with the field the core names. */
static void configurations(void) {
    static FoaicFoaic c;
    static FoaicCic cic;
    static FoaicVic vic;
    static FoaicAic aic;
    static FoaicFoaicGuarded g;
    FoaicFoaicConfig base;
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_PLANE, &base));
    const FoaicGuardConfig guard = foaic_paper_guard();
    FoaicFoaicConfig k;

#define FOAIC_BAD(mutation, code, field) \
    do {                                 \
        k = base;                        \
        mutation;                        \
        EXPECT(foaic_foaic_new(&c, &k), code, field); \
    } while (0)
    FOAIC_BAD(k.impedance.b = NAN, FOAIC_CODE_NON_FINITE, "b");
    FOAIC_BAD(k.impedance.m = INFINITY, FOAIC_CODE_NON_FINITE, "m");
    FOAIC_BAD(k.impedance.sample_period = 0.0f, FOAIC_CODE_NOT_POSITIVE, "sample_period");
    FOAIC_BAD(k.impedance.k = -1.0f, FOAIC_CODE_NEGATIVE, "k");
    FOAIC_BAD(k.impedance.max_velocity = -1.0f, FOAIC_CODE_NOT_POSITIVE, "max_velocity");
    FOAIC_BAD(k.estimator.eta1 = -75.0f, FOAIC_CODE_NOT_POSITIVE, "eta1");
    FOAIC_BAD(k.estimator.k_e_bounds = ((FoaicRange){5000.0f, 100.0f}), FOAIC_CODE_INVERTED_RANGE, "k_e_bounds");
    FOAIC_BAD(k.estimator.x_e_bounds = ((FoaicRange){1.0f, 1.0f}), FOAIC_CODE_INVERTED_RANGE, "x_e_bounds");
    FOAIC_BAD(k.estimator.x_e_bounds.hi = NAN, FOAIC_CODE_NON_FINITE, "x_e_bounds");
    FOAIC_BAD(k.estimator.x_e_hat0 = 2.0f, FOAIC_CODE_OUT_OF_RANGE, "x_e_hat0");
    FOAIC_BAD(k.estimator.law = 2, FOAIC_CODE_OUT_OF_RANGE, "law");
    FOAIC_BAD(k.estimator.contact_gating = 7, FOAIC_CODE_OUT_OF_RANGE, "contact_gating");
    FOAIC_BAD((k.estimator.contact_gating = 1, k.estimator.contact_threshold = NAN), FOAIC_CODE_NON_FINITE,
              "contact_threshold");
    FOAIC_BAD(k.fopid.kp = -0.1f, FOAIC_CODE_NEGATIVE, "kp");
    FOAIC_BAD(k.fopid.lambda = 1.5f, FOAIC_CODE_OUT_OF_RANGE, "lambda");
    FOAIC_BAD(k.fopid.mu = 0.0f, FOAIC_CODE_OUT_OF_RANGE, "mu");
    FOAIC_BAD(k.fopid.omega_h = 1e5f, FOAIC_CODE_ABOVE_NYQUIST, "omega_h");
    FOAIC_BAD(k.fopid.omega_b = 2e3f, FOAIC_CODE_INVERTED_RANGE, "omega_b..omega_h");
    FOAIC_BAD(k.fopid.output_limits = ((FoaicRange){10.0f, -10.0f}), FOAIC_CODE_INVERTED_RANGE, "output_limits");
    FOAIC_BAD(k.fopid.output_limits.lo = -INFINITY, FOAIC_CODE_NON_FINITE, "output_limits");
    FOAIC_BAD(k.fopid.integral = 2, FOAIC_CODE_OUT_OF_RANGE, "integral");
    FOAIC_BAD(k.fopid.derivative_rolloff_enabled = 3, FOAIC_CODE_OUT_OF_RANGE, "derivative_rolloff_enabled");
    FOAIC_BAD(k.fopid.derivative_rolloff = 1e5f, FOAIC_CODE_ABOVE_NYQUIST, "derivative_rolloff");
    FOAIC_BAD(k.fopid.derivative_rolloff = 0.0f, FOAIC_CODE_NOT_POSITIVE, "derivative_rolloff");
    k = base;
    k.fopid.derivative_rolloff_enabled = 0;
    k.fopid.derivative_rolloff = NAN; /* ignored without the roll-off */
    EXPECT_OK(foaic_foaic_new(&c, &k));
    k = base;
    k.fopid.integral = FOAIC_INTEGRAL_LITERAL;
    EXPECT_OK(foaic_foaic_new(&c, &k));
    static FoaicFoaicMeas meas;
    k = base;
    k.fopid.ki = NAN;
    EXPECT(foaic_foaic_meas_new(&meas, &k), FOAIC_CODE_NON_FINITE, "ki");

    /* CIC, AIC, VIC. */
    FoaicCicConfig ck = foaic_paper_cic();
    ck.k_e_hat = 0.5f;
    EXPECT(foaic_cic_new(&cic, &ck), FOAIC_CODE_OUT_OF_RANGE, "k_e_hat");
    ck = foaic_paper_cic();
    ck.x_e_hat = NAN;
    EXPECT(foaic_cic_new(&cic, &ck), FOAIC_CODE_NON_FINITE, "x_e_hat");
    EXPECT(foaic_cic_new(&cic, NULL), FOAIC_CODE_NULL_POINTER, "config");
    FoaicAicConfig ak = foaic_paper_aic();
    ak.estimator.eta2 = 0.0f;
    EXPECT(foaic_aic_new(&aic, &ak), FOAIC_CODE_NOT_POSITIVE, "eta2");
    FoaicVicConfig vk = foaic_paper_vic();
    vk.sigma = 0.5f; /* >= b T / m = 0.4 */
    EXPECT(foaic_vic_new(&vic, &vk), FOAIC_CODE_OUT_OF_RANGE, "sigma");
    vk = foaic_paper_vic();
    vk.sigma = -1e-3f;
    EXPECT(foaic_vic_new(&vic, &vk), FOAIC_CODE_NEGATIVE, "sigma");
    vk = foaic_paper_vic();
    vk.max_adaptive_force = 0.0f;
    EXPECT(foaic_vic_new(&vic, &vk), FOAIC_CODE_NOT_POSITIVE, "max_adaptive_force");

    /* The guard. */
#define GUARD_BAD(mutation, code, field)                        \
    do {                                                        \
        FoaicGuardConfig gk = guard;                            \
        mutation;                                               \
        EXPECT(foaic_foaic_guarded_new(&g, &base, &gk), code, field); \
    } while (0)
    GUARD_BAD(gk.force_limit = 0.0f, FOAIC_CODE_NOT_POSITIVE, "force_limit");
    GUARD_BAD(gk.max_force_step = NAN, FOAIC_CODE_NON_FINITE, "max_force_step");
    GUARD_BAD(gk.position_bounds = ((FoaicRange){1.0f, 0.0f}), FOAIC_CODE_INVERTED_RANGE, "position_bounds");
    GUARD_BAD(gk.force_ref_bounds.hi = INFINITY, FOAIC_CODE_NON_FINITE, "force_ref_bounds");
    GUARD_BAD(gk.max_rejected = 0, FOAIC_CODE_NOT_POSITIVE, "max_rejected");
    GUARD_BAD(gk.sample_period = 0.0f, FOAIC_CODE_NOT_POSITIVE, "sample_period");
    /* The supervision: every part's fields, named as `part.field`. */
    GUARD_BAD(gk.overload.absolute = 0.0f, FOAIC_CODE_NOT_POSITIVE, "overload.absolute");
    GUARD_BAD(gk.overload.absolute = 2000.0f, FOAIC_CODE_OUT_OF_RANGE, "overload.absolute"); /* > force_limit */
    GUARD_BAD(gk.overload.relative = -1.0f, FOAIC_CODE_NEGATIVE, "overload.relative");
    GUARD_BAD(gk.overload.margin = NAN, FOAIC_CODE_NON_FINITE, "overload.margin");
    GUARD_BAD(gk.retraction.speed = -0.2f, FOAIC_CODE_NOT_POSITIVE, "retraction.speed");
    GUARD_BAD(gk.retraction.acceleration = INFINITY, FOAIC_CODE_NON_FINITE, "retraction.acceleration");
    GUARD_BAD(gk.retraction.release_force = 0.0f, FOAIC_CODE_NOT_POSITIVE, "retraction.release_force");
    GUARD_BAD(gk.retraction.release_time = -1e-3f, FOAIC_CODE_NEGATIVE, "retraction.release_time");
    GUARD_BAD(gk.retraction.clearance = NAN, FOAIC_CODE_NON_FINITE, "retraction.clearance");
    GUARD_BAD(gk.retraction.max_distance = 0.0f, FOAIC_CODE_NOT_POSITIVE, "retraction.max_distance");
    GUARD_BAD(gk.missed.hold_after = 0, FOAIC_CODE_NOT_POSITIVE, "missed.hold_after");
    GUARD_BAD(gk.missed.retract_after = gk.missed.hold_after, FOAIC_CODE_OUT_OF_RANGE, "missed.retract_after");
    GUARD_BAD(gk.shaping_enabled = 2, FOAIC_CODE_OUT_OF_RANGE, "shaping_enabled");
    GUARD_BAD((gk.shaping_enabled = 1, gk.shaping = foaic_paper_shaping(), gk.shaping.max_velocity = 0.0f),
              FOAIC_CODE_NOT_POSITIVE, "shaping.max_velocity");
    GUARD_BAD((gk.shaping_enabled = 1, gk.shaping = foaic_paper_shaping(), gk.shaping.max_acceleration = NAN),
              FOAIC_CODE_NON_FINITE, "shaping.max_acceleration");
    GUARD_BAD((gk.shaping_enabled = 1, gk.shaping = foaic_paper_shaping(), gk.shaping.force_rate = -1.0f),
              FOAIC_CODE_NOT_POSITIVE, "shaping.force_rate");
    GUARD_BAD((gk.shaping_enabled = 1, gk.shaping = foaic_paper_shaping(), gk.shaping.max_velocity = 0.1f),
              FOAIC_CODE_OUT_OF_RANGE, "retraction.speed"); /* retraction faster than the shaping allows */
    GUARD_BAD((gk.shaping_enabled = 1, gk.shaping = foaic_paper_shaping(), gk.shaping.max_acceleration = 1.0f),
              FOAIC_CODE_OUT_OF_RANGE, "retraction.acceleration");
    GUARD_BAD(gk.tare_enabled = 3, FOAIC_CODE_OUT_OF_RANGE, "tare_enabled");
    GUARD_BAD((gk.tare_enabled = 1, gk.tare = foaic_paper_tare(), gk.tare.samples = 1),
              FOAIC_CODE_OUT_OF_RANGE, "tare.samples");
    GUARD_BAD((gk.tare_enabled = 1, gk.tare = foaic_paper_tare(), gk.tare.max_std = 0.0f),
              FOAIC_CODE_NOT_POSITIVE, "tare.max_std");
    GUARD_BAD(gk.force_low_pass_enabled = 255, FOAIC_CODE_OUT_OF_RANGE, "force_low_pass_enabled");
    GUARD_BAD((gk.force_low_pass_enabled = 1, gk.force_low_pass = 0.0f), FOAIC_CODE_NOT_POSITIVE, "force_low_pass");
    GUARD_BAD((gk.force_low_pass_enabled = 1, gk.force_low_pass = 2e4f), /* pi/T = 15708 rad/s */
              FOAIC_CODE_ABOVE_NYQUIST, "force_low_pass");
    {
        /* Parts that are off are not read: NaN there is accepted; the presets turned on build. */
        FoaicGuardConfig gk = guard;
        gk.shaping.max_velocity = NAN;
        gk.tare.max_std = NAN;
        gk.force_low_pass = NAN;
        EXPECT_OK(foaic_foaic_guarded_new(&g, &base, &gk));
        gk.shaping_enabled = 1;
        gk.shaping = foaic_paper_shaping();
        gk.tare_enabled = 1;
        gk.tare = foaic_paper_tare();
        gk.force_low_pass_enabled = 1;
        gk.force_low_pass = FOAIC_PAPER_FORCE_LOW_PASS;
        EXPECT_OK(foaic_foaic_guarded_new(&g, &base, &gk));
        CHECK(gk.overload.absolute == foaic_paper_overload().absolute &&
              gk.retraction.max_distance == foaic_paper_retraction().max_distance &&
              gk.missed.retract_after == foaic_paper_missed().retract_after);
    }
    /* The inner controller's error comes first through the guarded constructor too. */
    k = base;
    k.fopid.kd = -1.0f;
    EXPECT(foaic_foaic_guarded_new(&g, &k, &guard), FOAIC_CODE_NEGATIVE, "kd");
}

/* Bad precomputed coefficients: the f32 checks of from_coefficients. */
static void coefficients(void) {
    static FoaicFoaic c;
    FoaicFoaicConfig cfg;
    FoaicFoaicCoefficients base, k;
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_SINE, &cfg));
    EXPECT_OK(foaic_foaic_new(&c, &cfg));
    EXPECT_OK(foaic_foaic_coefficients(&c, &base));
#define COEFF_BAD(mutation, code, field)                         \
    do {                                                         \
        k = base;                                                \
        mutation;                                                \
        EXPECT(foaic_foaic_from_coefficients(&c, &k), code, field); \
    } while (0)
    COEFF_BAD(k.impedance.phi_minus_i[0][1] = NAN, FOAIC_CODE_NON_FINITE, "phi_minus_i");
    COEFF_BAD(k.impedance.phi_minus_i[1][1] = 0.5f, FOAIC_CODE_OUT_OF_RANGE, "phi_minus_i");
    COEFF_BAD(k.impedance.gamma[1] = INFINITY, FOAIC_CODE_NON_FINITE, "gamma");
    COEFF_BAD(k.impedance.max_displacement = 0.0f, FOAIC_CODE_NOT_POSITIVE, "max_displacement");
    COEFF_BAD(k.impedance.max_velocity = NAN, FOAIC_CODE_NON_FINITE, "max_velocity");
    COEFF_BAD(k.estimator.t_eta1 = 0.0f, FOAIC_CODE_NOT_POSITIVE, "t_eta1");
    COEFF_BAD(k.estimator.t_eta2 = NAN, FOAIC_CODE_NON_FINITE, "t_eta2");
    COEFF_BAD(k.estimator.law = 9, FOAIC_CODE_OUT_OF_RANGE, "law");
    COEFF_BAD(k.estimator.contact_gating = 2, FOAIC_CODE_OUT_OF_RANGE, "contact_gating");
    COEFF_BAD((k.estimator.contact_gating = 1, k.estimator.contact_threshold = NAN), FOAIC_CODE_NON_FINITE,
              "contact_threshold");
    COEFF_BAD(k.estimator.k_e_bounds = ((FoaicRange){1e6f, 100.0f}), FOAIC_CODE_INVERTED_RANGE, "k_e_bounds");
    COEFF_BAD(k.estimator.k_e_bounds.lo = 0.5f, FOAIC_CODE_OUT_OF_RANGE, "k_e_bounds");
    COEFF_BAD(k.estimator.x_e_hat0 = 2.0f, FOAIC_CODE_OUT_OF_RANGE, "x_e_hat0");
    COEFF_BAD(k.estimator.k_e_hat0 = INFINITY, FOAIC_CODE_NON_FINITE, "k_e_hat0");
    COEFF_BAD(k.fopid.kd = -0.25f, FOAIC_CODE_NEGATIVE, "kd");
    COEFF_BAD(k.fopid.derivative.branches[2].weight = NAN, FOAIC_CODE_NON_FINITE, "branches");
    COEFF_BAD(k.fopid.derivative.branches[0].pole_distance = 2.5f, FOAIC_CODE_OUT_OF_RANGE, "branches");
    COEFF_BAD(k.fopid.derivative.differentiating = 2, FOAIC_CODE_OUT_OF_RANGE, "differentiating");
    COEFF_BAD(k.fopid.integral.filter.identity = 5, FOAIC_CODE_OUT_OF_RANGE, "identity");
    COEFF_BAD(k.fopid.integral.filter.identity = 1, FOAIC_CODE_OUT_OF_RANGE, "identity");
    COEFF_BAD(k.fopid.integral.filter.sample_period = -1.0f, FOAIC_CODE_NOT_POSITIVE, "sample_period");
    COEFF_BAD(k.fopid.integral.half_period = 1e-3f, FOAIC_CODE_OUT_OF_RANGE, "half_period");
    COEFF_BAD(k.fopid.integral.realization = 3, FOAIC_CODE_OUT_OF_RANGE, "realization");
    COEFF_BAD(k.fopid.derivative.sample_period = 1e-3f, FOAIC_CODE_OUT_OF_RANGE, "derivative");
    COEFF_BAD(k.fopid.has_rolloff = 2, FOAIC_CODE_OUT_OF_RANGE, "has_rolloff");
    COEFF_BAD(k.fopid.rolloff.pole_distance = 0.0f, FOAIC_CODE_OUT_OF_RANGE, "rolloff");
    COEFF_BAD(k.fopid.output_limits = ((FoaicRange){0.0f, 0.0f}), FOAIC_CODE_INVERTED_RANGE, "output_limits");
    COEFF_BAD(k.fopid.offset_decay = 2.0f, FOAIC_CODE_OUT_OF_RANGE, "offset_decay");
    k = base;
    k.fopid.has_rolloff = 0;
    k.fopid.rolloff.a = NAN; /* ignored without the roll-off */
    EXPECT_OK(foaic_foaic_from_coefficients(&c, &k));
    static FoaicFoaicMeas meas;
    k = base;
    k.fopid.ki = INFINITY;
    EXPECT(foaic_foaic_meas_from_coefficients(&meas, &k), FOAIC_CODE_NON_FINITE, "ki");
    EXPECT_OK(foaic_foaic_meas_from_coefficients(&meas, &base));
    /* The round trip is exact: the rebuilt controller's coefficients are the same bits. */
    FoaicFoaicCoefficients again;
    EXPECT_OK(foaic_foaic_from_coefficients(&c, &base));
    EXPECT_OK(foaic_foaic_coefficients(&c, &again));
    CHECK(memcmp(&again.fopid.derivative.branches, &base.fopid.derivative.branches,
                 sizeof base.fopid.derivative.branches) == 0);
    CHECK(memcmp(&again.impedance.phi_minus_i, &base.impedance.phi_minus_i, sizeof base.impedance.phi_minus_i) == 0);
}

/* The guard's rejections, the supervisor's mode and the missed-sample rule reach C through
 * the status. */
static void guard_status(void) {
    static FoaicFoaicGuarded g;
    static FoaicFoaicGuardedState st;
    FoaicFoaicConfig cfg;
    FoaicGuardConfig guard = foaic_paper_guard();
    guard.max_rejected = 3;
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_PLANE, &cfg));
    EXPECT_OK(foaic_foaic_guarded_new(&g, &cfg, &guard));
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    FoaicCommand cmd;
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd));
    CHECK(!cmd.status.safe_state && cmd.status.rejection == FOAIC_REJECTION_NONE && cmd.status.in_contact);
    CHECK(cmd.status.mode == FOAIC_MODE_CONTACT);
    FoaicSample nan_force = {NAN, 0.3f, 12.0f};
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, nan_force, &cmd));
    CHECK(cmd.status.rejection == FOAIC_REJECTION_FORCE_NOT_FINITE && isfinite(cmd.x_d));
    FoaicSample far = {1.0f, 5.0f, 12.0f};
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, far, &cmd));
    CHECK(cmd.status.rejection == FOAIC_REJECTION_POSITION_OUT_OF_RANGE);
    FoaicSample bad_ref = {1.0f, 0.3f, -1.0f};
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, bad_ref, &cmd));
    CHECK(cmd.status.safe_state && cmd.status.mode == FOAIC_MODE_FAULTED && cmd.u == 0.0f);
    FoaicSupervisor sup;
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(sup.mode == FOAIC_MODE_FAULTED && sup.fault == FOAIC_FAULT_REJECTED_SAMPLES && sup.safe_state &&
          sup.bias == 0.0f);
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd)); /* latched */
    CHECK(cmd.status.mode == FOAIC_MODE_FAULTED);
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd));
    CHECK(!cmd.status.safe_state && cmd.status.mode == FOAIC_MODE_CONTACT);

    /* An overload (a plausible reading above min(400 N, 4 f_r + 100 N) = 148 N, reached in
     * steps below max_force_step) starts the protective retraction in that sample. */
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    int overload_at = -1;
    for (int i = 0; i < 40 && overload_at < 0; i++) {
        FoaicSample s = {1.0f + 5.0f * (float)i, 0.3f, 12.0f};
        EXPECT_OK(foaic_foaic_guarded_step(&g, &st, s, &cmd));
        if (cmd.status.mode == FOAIC_MODE_OVERLOAD) overload_at = i;
    }
    CHECK(overload_at == 30); /* 1 + 5 * 30 = 151 N, the first reading above 148 N */
    CHECK(cmd.status.safe_state && cmd.u == 0.0f);
    float x0 = cmd.x_d;
    FoaicSample released = {0.0f, 0.3f, 12.0f}; /* below the 1 N release threshold */
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, released, &cmd));
    CHECK(cmd.status.mode == FOAIC_MODE_RETRACTING && cmd.u == 0.0f);
    /* Released after 20 ms below 1 N plus the 5 mm clearance, then holding (latched). */
    int held_at = -1;
    for (int i = 0; i < 5000 && held_at < 0; i++) {
        EXPECT_OK(foaic_foaic_guarded_step(&g, &st, released, &cmd));
        if (cmd.status.mode == FOAIC_MODE_RELEASED_HOLDING) held_at = i;
    }
    CHECK(held_at > 100 && cmd.x_d < x0 && x0 - cmd.x_d <= foaic_paper_retraction().max_distance);
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd));
    CHECK(cmd.status.mode == FOAIC_MODE_RELEASED_HOLDING && cmd.status.safe_state);
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(sup.mode == FOAIC_MODE_RELEASED_HOLDING && sup.fault == FOAIC_FAULT_NONE && sup.safe_state);

    /* Missed samples: the paper's rule coasts 4, holds from the 5th, faults at the 100th. */
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd));
    FoaicCommand last = cmd;
    FoaicMissedConfig m = foaic_paper_missed();
    for (unsigned i = 1; i < m.hold_after; i++) {
        EXPECT_OK(foaic_foaic_guarded_missed(&g, &st, &cmd));
        CHECK(cmd.status.rejection == FOAIC_REJECTION_MISSED && cmd.status.mode == FOAIC_MODE_CONTACT);
    }
    CHECK(cmd.x_d != last.x_d); /* coasting steps the controller */
    EXPECT_OK(foaic_foaic_guarded_missed(&g, &st, &cmd));
    last = cmd;
    for (unsigned i = m.hold_after + 1; i < m.retract_after; i++) {
        EXPECT_OK(foaic_foaic_guarded_missed(&g, &st, &cmd));
    }
    CHECK(cmd.x_d == last.x_d && cmd.status.mode == FOAIC_MODE_CONTACT); /* holding */
    EXPECT_OK(foaic_foaic_guarded_missed(&g, &st, &cmd));
    CHECK(cmd.status.mode == FOAIC_MODE_FAULTED && cmd.status.safe_state && cmd.u == 0.0f);
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(sup.mode == FOAIC_MODE_FAULTED && sup.fault == FOAIC_FAULT_MISSED_SAMPLES && sup.safe_state);
    /* A sample in between clears the count. */
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    for (unsigned i = 0; i < 3u * m.retract_after; i++) {
        if (i % 50 == 0) {
            EXPECT_OK(foaic_foaic_guarded_step(&g, &st, SAMPLE, &cmd));
        } else {
            EXPECT_OK(foaic_foaic_guarded_missed(&g, &st, &cmd));
        }
    }
    CHECK(cmd.status.mode == FOAIC_MODE_CONTACT);
    /* Every guarded type has the call. */
    static FoaicCicGuarded cg;
    static FoaicCicGuardedState cgs;
    FoaicCicConfig ck = foaic_paper_cic();
    EXPECT_OK(foaic_cic_guarded_new(&cg, &ck, &guard));
    EXPECT_OK(foaic_cic_guarded_reset(&cgs));
    EXPECT_OK(foaic_cic_guarded_missed(&cg, &cgs, &cmd));
    CHECK(cmd.status.rejection == FOAIC_REJECTION_MISSED && cmd.status.mode == FOAIC_MODE_APPROACH);
    static FoaicAicGuarded ag;
    static FoaicAicGuardedState ags;
    FoaicAicConfig ak = foaic_paper_aic();
    EXPECT_OK(foaic_aic_guarded_new(&ag, &ak, &guard));
    EXPECT_OK(foaic_aic_guarded_reset(&ags));
    EXPECT(foaic_aic_guarded_missed(&ag, NULL, &cmd), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT_OK(foaic_aic_guarded_missed(&ag, &ags, &cmd));
    static FoaicVicGuarded vg;
    static FoaicVicGuardedState vgs;
    FoaicVicConfig vk = foaic_paper_vic();
    EXPECT_OK(foaic_vic_guarded_new(&vg, &vk, &guard));
    EXPECT_OK(foaic_vic_guarded_reset(&vgs));
    EXPECT_OK(foaic_vic_guarded_missed(&vg, &vgs, &cmd));
    static FoaicFoaicMeasGuarded mg;
    static FoaicFoaicMeasGuardedState mgs;
    EXPECT_OK(foaic_foaic_meas_guarded_new(&mg, &cfg, &guard));
    EXPECT_OK(foaic_foaic_meas_guarded_reset(&mgs));
    EXPECT(foaic_foaic_meas_guarded_missed(NULL, &mgs, &cmd), FOAIC_CODE_NULL_POINTER, "controller");
    EXPECT_OK(foaic_foaic_meas_guarded_missed(&mg, &mgs, &cmd));
    CHECK(cmd.status.rejection == FOAIC_REJECTION_MISSED);

    /* An unguarded FOAIC on the same bad input stays finite (the core's documented behaviour)
     * and reports no supervisor. */
    static FoaicFoaic c;
    static FoaicFoaicState cs;
    EXPECT_OK(foaic_foaic_new(&c, &cfg));
    EXPECT_OK(foaic_foaic_reset(&cs));
    EXPECT_OK(foaic_foaic_step(&c, &cs, nan_force, &cmd));
    CHECK(isfinite(cmd.x_d) && isfinite(cmd.u) && cmd.status.mode == FOAIC_MODE_UNGUARDED);
}

/* The supervisor queries (`*_guarded_supervisor`): their error paths, the tare's bias and
 * refusal, and the same on every guarded type and on three axes. */
static void supervisor_queries(void) {
    static FoaicFoaicGuarded g;
    static FoaicFoaicGuardedState st, never_st;
    FoaicFoaicConfig cfg;
    FoaicGuardConfig guard = foaic_paper_guard();
    guard.tare_enabled = 1;
    guard.tare = foaic_paper_tare();
    guard.tare.samples = 4;
    EXPECT_OK(foaic_paper_foaic(FOAIC_PAPER_PLANE, &cfg));
    EXPECT_OK(foaic_foaic_guarded_new(&g, &cfg, &guard));
    FoaicSupervisor sup, sups[4];
    EXPECT(foaic_foaic_guarded_supervisor(NULL, &sup), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_guarded_supervisor(&never_st, &sup), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT(foaic_foaic_guarded_supervisor(MISALIGNED(FoaicFoaicGuardedState, &st), &sup), FOAIC_CODE_MISALIGNED,
           "state");
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    EXPECT(foaic_foaic_guarded_supervisor(&st, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_foaic_guarded_supervisor(&st, MISALIGNED(FoaicSupervisor, &sups[0])), FOAIC_CODE_MISALIGNED, "out");
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(sup.mode == FOAIC_MODE_APPROACH && sup.fault == FOAIC_FAULT_NONE && !sup.safe_state && sup.bias == 0.0f);
    /* Four free-space readings 0.5, 0.7, 0.5, 0.7 N: the tare's bias is their mean. */
    FoaicCommand cmd;
    for (int i = 0; i < 4; i++) {
        FoaicSample s = {i % 2 ? 0.7f : 0.5f, 0.3f, 12.0f};
        EXPECT_OK(foaic_foaic_guarded_step(&g, &st, s, &cmd));
    }
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(fabsf(sup.bias - 0.6f) <= 1e-6f && sup.fault == FOAIC_FAULT_NONE && !sup.safe_state);
    /* Readings 0, 10, 0, 10 N vary more than tare.max_std = 0.5 N: refused, a fault. */
    EXPECT_OK(foaic_foaic_guarded_reset(&st));
    for (int i = 0; i < 4; i++) {
        FoaicSample s = {i % 2 ? 10.0f : 0.0f, 0.3f, 12.0f};
        EXPECT_OK(foaic_foaic_guarded_step(&g, &st, s, &cmd));
    }
    EXPECT_OK(foaic_foaic_guarded_supervisor(&st, &sup));
    CHECK(sup.mode == FOAIC_MODE_FAULTED && sup.fault == FOAIC_FAULT_TARE_REFUSED && sup.safe_state &&
          sup.bias == 0.0f);
    CHECK(cmd.status.mode == FOAIC_MODE_FAULTED);

    /* Every guarded type has the query. */
    static FoaicCicGuardedState cs;
    static FoaicAicGuardedState as;
    static FoaicVicGuardedState vs;
    static FoaicFoaicMeasGuardedState ms;
    EXPECT(foaic_cic_guarded_supervisor(&cs, &sup), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT_OK(foaic_cic_guarded_reset(&cs));
    EXPECT_OK(foaic_cic_guarded_supervisor(&cs, &sup));
    EXPECT(foaic_aic_guarded_supervisor(NULL, &sup), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT_OK(foaic_aic_guarded_reset(&as));
    EXPECT_OK(foaic_aic_guarded_supervisor(&as, &sup));
    EXPECT_OK(foaic_vic_guarded_reset(&vs));
    EXPECT(foaic_vic_guarded_supervisor(&vs, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT_OK(foaic_vic_guarded_supervisor(&vs, &sup));
    EXPECT_OK(foaic_foaic_meas_guarded_reset(&ms));
    EXPECT_OK(foaic_foaic_meas_guarded_supervisor(&ms, &sup));
    CHECK(sup.mode == FOAIC_MODE_APPROACH && sup.fault == FOAIC_FAULT_NONE);

    /* Three axes: one supervisor per axis. */
    static FoaicFoaicGuardedCartesian3 g3;
    static FoaicFoaicGuardedCartesian3State st3, never_st3;
    EXPECT_OK(foaic_foaic_guarded_cartesian3_new(&g3, &g, &g, &g));
    EXPECT(foaic_foaic_guarded_cartesian3_supervisor(NULL, sups), FOAIC_CODE_NULL_POINTER, "state");
    EXPECT(foaic_foaic_guarded_cartesian3_supervisor(&never_st3, sups), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT_OK(foaic_foaic_guarded_cartesian3_reset(&st3));
    EXPECT(foaic_foaic_guarded_cartesian3_supervisor(&st3, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT(foaic_foaic_guarded_cartesian3_supervisor(&st3, MISALIGNED(FoaicSupervisor, &sups[0])),
           FOAIC_CODE_MISALIGNED, "out");
    FoaicSample samples[3];
    FoaicCommand cmds[3];
    for (int i = 0; i < 4; i++) {
        samples[0] = (FoaicSample){0.25f, 0.3f, 12.0f};                   /* x: tared, bias 0.25 N */
        samples[1] = (FoaicSample){i % 2 ? 10.0f : 0.0f, 0.3f, 12.0f};    /* y: refused */
        samples[2] = (FoaicSample){i % 2 ? 0.7f : 0.5f, 0.3f, 12.0f};     /* z: tared, bias 0.6 N */
        EXPECT_OK(foaic_foaic_guarded_cartesian3_step(&g3, &st3, samples, cmds));
    }
    EXPECT_OK(foaic_foaic_guarded_cartesian3_supervisor(&st3, sups));
    CHECK(sups[0].bias == 0.25f && sups[0].fault == FOAIC_FAULT_NONE && !sups[0].safe_state);
    CHECK(sups[1].fault == FOAIC_FAULT_TARE_REFUSED && sups[1].mode == FOAIC_MODE_FAULTED);
    CHECK(fabsf(sups[2].bias - 0.6f) <= 1e-6f && sups[2].fault == FOAIC_FAULT_NONE);
    static FoaicCicGuardedCartesian3State cs3;
    static FoaicAicGuardedCartesian3State as3;
    static FoaicVicGuardedCartesian3State vs3;
    static FoaicFoaicMeasGuardedCartesian3State ms3;
    EXPECT_OK(foaic_cic_guarded_cartesian3_reset(&cs3));
    EXPECT_OK(foaic_cic_guarded_cartesian3_supervisor(&cs3, sups));
    EXPECT_OK(foaic_aic_guarded_cartesian3_reset(&as3));
    EXPECT_OK(foaic_aic_guarded_cartesian3_supervisor(&as3, sups));
    EXPECT(foaic_vic_guarded_cartesian3_supervisor(&vs3, sups), FOAIC_CODE_NOT_CONSTRUCTED, "state");
    EXPECT_OK(foaic_vic_guarded_cartesian3_reset(&vs3));
    EXPECT_OK(foaic_vic_guarded_cartesian3_supervisor(&vs3, sups));
    EXPECT_OK(foaic_foaic_meas_guarded_cartesian3_reset(&ms3));
    EXPECT(foaic_foaic_meas_guarded_cartesian3_supervisor(&ms3, NULL), FOAIC_CODE_NULL_POINTER, "out");
    EXPECT_OK(foaic_foaic_meas_guarded_cartesian3_supervisor(&ms3, sups));
    CHECK(sups[2].mode == FOAIC_MODE_APPROACH);
}

static void messages(void) {
    for (int code = 0; code <= 9; code++) {
        const char *m = foaic_code_message(code);
        CHECK(m != NULL && strlen(m) > 0 && strcmp(m, "unknown error code") != 0);
    }
    CHECK(strcmp(foaic_code_message(-1), "unknown error code") == 0);
    CHECK(strcmp(foaic_code_message(FOAIC_CODE_NON_FINITE), "is not finite") == 0);
}

int errors_run_all(void) {
    pointers();
    configurations();
    coefficients();
    guard_status();
    supervisor_queries();
    messages();
    printf("errors: %u checks, %u failed\n", checks, misses);
    return misses == 0 ? 0 : 1;
}
