/*
 * build_example.c: the program core/ffi/tests/run builds with the README's Makefile and CMake
 * snippets (copied as main.c next to loop1d.h), so that the documented build is the tested
 * one. It is the README's usage example closing the paper's plane-constant loop (loop1d.h)
 * with FOAIC: it prints the case's RESULT line, which the run script compares with the Rust
 * host's, and exits with status 1 if a call fails.
 */
#include <stdio.h>

#include "foaic.h"
#include "loop1d.h"

static FoaicFoaic ctl; /* FOAIC_FOAIC_SIZE bytes, caller-owned */
static FoaicFoaicState st;

static int failed(FoaicError e, const char *call) {
    if (e.code == FOAIC_CODE_OK) return 0;
    printf("FAIL %s: %.*s %s\n", call, (int)e.field_len, e.field, foaic_code_message(e.code));
    return 1;
}

int main(void) {
    const LoopScenario *s = &LOOP_SCENARIOS[0];
    FoaicFoaicConfig cfg;
    FoaicCommand cmd;
    if (failed(foaic_paper_foaic(FOAIC_PAPER_PLANE, &cfg), "foaic_paper_foaic") ||
        failed(foaic_foaic_new(&ctl, &cfg), "foaic_foaic_new") ||
        failed(foaic_foaic_initial_state(&ctl, s->f_r, &st), "foaic_foaic_initial_state") ||
        failed(foaic_foaic_initial_command(&ctl, s->f_r, &cmd), "foaic_foaic_initial_command")) {
        return 1;
    }
    float x = cmd.x_d;
    LoopChecksum sum = loop_checksum_new();
    for (uint32_t k = 0; k < LOOP_STEPS; k++) { /* every period */
        float f_e = loop_force(s, k, x);
        loop_checksum_push(&sum, f_e);
        if (failed(foaic_foaic_step(&ctl, &st, (FoaicSample){.f_e = f_e, .x = x, .f_r = s->f_r}, &cmd),
                   "foaic_foaic_step")) {
            return 1;
        }
        x = cmd.x_d;
    }
    printf("RESULT foaic %s checksum=0x%016llx\n", s->name, (unsigned long long)sum.value);
    return 0;
}
