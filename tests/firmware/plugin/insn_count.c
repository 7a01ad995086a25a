/*
 * insn_count.c: a QEMU TCG plugin that counts the guest instructions executed from the entry
 * of a function to its return site, once per call, and prints per-function statistics.
 *
 * Debian's qemu-system-arm (7.2) supports plugins (API version 1) but ships no qemu-plugin.h,
 * so the few API declarations used here are written out below; they match
 * include/qemu/qemu-plugin.h of QEMU 7.2 (plugin API version 1).
 *
 * Arguments (each `-plugin insn_count.so,ARG,ARG,...`):
 *   fn=NAME:ENTRY:RET[:RET...]  count from the instruction at ENTRY (the function's first
 *                               instruction) up to, not including, the instruction at any
 *                               RET (the return site(s): the instruction after each `bl`
 *                               to the function). Addresses in hex (0x...); bit 0 (Thumb)
 *                               is ignored. Up to 16 functions.
 *   phase=ADDR                  entry address of a marker function: each execution of it
 *                               starts a new phase (1, 2, ...; 0 before the first), and every
 *                               call is also accounted to the phase it ran in. This separates
 *                               runs of one function (or of functions the compiler folded into
 *                               one) in successive parts of the firmware.
 *   hist=PHASE:PATH             also count executions per instruction address while one of
 *                               the functions is active in phase PHASE, and write them to PATH
 *                               as `ADDR COUNT` lines (hex, decimal): the input of the
 *                               instruction-class breakdown. Costs one callback per executed
 *                               instruction, so it slows the run.
 *   out=PATH                    write the report to PATH (default: stderr).
 *
 * Counting: every instruction gets an inline 64-bit add (fast, no helper call) to one global
 * counter; only ENTRY and RET instructions get a callback, which snapshots the counter. The
 * count of one call is the counter difference between the RET callback and the ENTRY
 * callback; since both callbacks run at the same point relative to the inline add of their
 * instruction, the difference is exactly the number of instructions executed from ENTRY
 * (inclusive) to RET (exclusive). Only one vCPU exists on the M-profile boards used here.
 *
 * Report lines: `insn_count NAME phase=all calls=C min=A max=B mean=M total=T unmatched=U`,
 * then one `insn_count NAME phase=P ...` line per phase in which NAME was called.
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <inttypes.h>

/* ---- QEMU plugin API v1 (QEMU 7.2), the subset used ---- */
typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* only passed through, never read */
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);

extern void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
extern size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
extern struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
extern uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
extern void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                                   enum qemu_plugin_cb_flags flags, void *userdata);
extern void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *insn, enum qemu_plugin_op op,
                                                       void *ptr, uint64_t imm);
extern void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
extern void qemu_plugin_outs(const char *string);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

/* ---- plugin state ---- */
#define MAX_FUNCS 16
#define MAX_RETS 8
#define MAX_PHASES 64

struct stats {
    uint64_t calls, min, max, total;
};

struct func {
    char name[64];
    uint64_t entry;
    uint64_t rets[MAX_RETS];
    int n_rets;
    bool active;        /* between ENTRY and RET */
    uint64_t start;     /* counter snapshot at ENTRY */
    struct stats all;
    struct stats phase[MAX_PHASES];
    uint64_t unmatched; /* ENTRY seen again while active (recursion or a missed return) */
};

static struct func funcs[MAX_FUNCS];
static int n_funcs;
static uint64_t counter; /* executed instructions, incremented inline */
static char *out_path;
static uint64_t phase_marker; /* entry address of the phase marker, 0 = none */
static unsigned phase;        /* current phase, saturating at MAX_PHASES - 1 */
static bool phase_overflow;
static int n_active;          /* functions between ENTRY and RET */
#define HIST_SPAN (1u << 20)  /* code addresses [0, 1 MiB): flash of both boards */
static uint64_t *hist;        /* executions per halfword address, or NULL */
static unsigned hist_phase;
static char *hist_path;

static void on_insn(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    if (n_active > 0 && phase == hist_phase) {
        hist[(uintptr_t)udata >> 1]++;
    }
}

static void add(struct stats *s, uint64_t n)
{
    if (s->calls == 0 || n < s->min) {
        s->min = n;
    }
    if (n > s->max) {
        s->max = n;
    }
    s->total += n;
    s->calls++;
}

static void on_phase(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    if (phase + 1 < MAX_PHASES) {
        phase++;
    } else {
        phase_overflow = true;
    }
}

static void on_entry(unsigned int vcpu, void *udata)
{
    struct func *f = udata;
    (void)vcpu;
    if (f->active) {
        f->unmatched++;
    } else {
        n_active++;
    }
    f->active = true;
    f->start = counter;
}

static void on_return(unsigned int vcpu, void *udata)
{
    struct func *f = udata;
    (void)vcpu;
    if (!f->active) {
        return; /* the return site executed without a call through ENTRY (not ours) */
    }
    uint64_t n = counter - f->start;
    f->active = false;
    n_active--;
    add(&f->all, n);
    add(&f->phase[phase], n);
}

static void tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t pc = qemu_plugin_insn_vaddr(insn) & ~(uint64_t)1;
        /* The inline add is registered first on every instruction, so each callback below
         * sees the counter already including its own instruction: consistent for both ends. */
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &counter, 1);
        if (phase_marker != 0 && pc == phase_marker) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_phase, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        for (int f = 0; f < n_funcs; f++) {
            if (pc == funcs[f].entry) {
                qemu_plugin_register_vcpu_insn_exec_cb(insn, on_entry, QEMU_PLUGIN_CB_NO_REGS, &funcs[f]);
            }
            for (int r = 0; r < funcs[f].n_rets; r++) {
                if (pc == funcs[f].rets[r]) {
                    qemu_plugin_register_vcpu_insn_exec_cb(insn, on_return, QEMU_PLUGIN_CB_NO_REGS, &funcs[f]);
                }
            }
        }
        /* After the entry/return callbacks, so that the histogram, like the counts, includes
         * the entry instruction and excludes the return site. */
        if (hist != NULL && pc < HIST_SPAN) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_insn, QEMU_PLUGIN_CB_NO_REGS, (void *)(uintptr_t)pc);
        }
    }
}

static void at_exit(qemu_plugin_id_t id, void *udata)
{
    (void)id;
    (void)udata;
    FILE *out = stderr;
    if (out_path != NULL) {
        out = fopen(out_path, "w");
        if (out == NULL) {
            fprintf(stderr, "insn_count: cannot open %s for writing\n", out_path);
            out = stderr;
        }
    }
    fprintf(out, "insn_count total executed=%" PRIu64 " phases=%u%s\n", counter, phase,
            phase_overflow ? " phase_overflow" : "");
    for (int f = 0; f < n_funcs; f++) {
        struct func *fn = &funcs[f];
        for (int p = -1; p < MAX_PHASES; p++) {
            struct stats *s = p < 0 ? &fn->all : &fn->phase[p];
            if (p >= 0 && s->calls == 0) {
                continue;
            }
            char label[16];
            if (p < 0) {
                snprintf(label, sizeof(label), "all");
            } else {
                snprintf(label, sizeof(label), "%d", p);
            }
            fprintf(out, "insn_count %s phase=%s calls=%" PRIu64 " min=%" PRIu64 " max=%" PRIu64
                    " mean=%.1f total=%" PRIu64 " unmatched=%" PRIu64 "\n",
                    fn->name, label, s->calls, s->min, s->max,
                    s->calls ? (double)s->total / (double)s->calls : 0.0, s->total, fn->unmatched);
        }
    }
    if (out != stderr) {
        fclose(out);
    }
    if (hist != NULL) {
        FILE *h = fopen(hist_path, "w");
        if (h == NULL) {
            fprintf(stderr, "insn_count: cannot open %s for writing\n", hist_path);
            return;
        }
        for (uint64_t i = 0; i < HIST_SPAN / 2; i++) {
            if (hist[i] != 0) {
                fprintf(h, "%" PRIx64 " %" PRIu64 "\n", i << 1, hist[i]);
            }
        }
        fclose(h);
    }
}

/* Parses `NAME:ENTRY:RET[:RET...]`. Returns 0 on success. */
static int parse_fn(const char *spec)
{
    if (n_funcs >= MAX_FUNCS) {
        fprintf(stderr, "insn_count: more than %d functions\n", MAX_FUNCS);
        return -1;
    }
    struct func *f = &funcs[n_funcs];
    memset(f, 0, sizeof(*f));
    char buf[512];
    snprintf(buf, sizeof(buf), "%s", spec);
    char *save = NULL;
    char *tok = strtok_r(buf, ":", &save);
    if (tok == NULL) {
        return -1;
    }
    snprintf(f->name, sizeof(f->name), "%s", tok);
    tok = strtok_r(NULL, ":", &save);
    if (tok == NULL) {
        fprintf(stderr, "insn_count: fn=%s has no entry address\n", spec);
        return -1;
    }
    f->entry = strtoull(tok, NULL, 0) & ~(uint64_t)1;
    while ((tok = strtok_r(NULL, ":", &save)) != NULL) {
        if (f->n_rets >= MAX_RETS) {
            fprintf(stderr, "insn_count: fn=%s has more than %d return sites\n", spec, MAX_RETS);
            return -1;
        }
        f->rets[f->n_rets++] = strtoull(tok, NULL, 0) & ~(uint64_t)1;
    }
    if (f->entry == 0 || f->n_rets == 0) {
        fprintf(stderr, "insn_count: fn=%s needs NAME:ENTRY:RET[:RET...]\n", spec);
        return -1;
    }
    n_funcs++;
    return 0;
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info,
                                                               int argc, char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++) {
        if (strncmp(argv[i], "fn=", 3) == 0) {
            if (parse_fn(argv[i] + 3) != 0) {
                return -1;
            }
        } else if (strncmp(argv[i], "phase=", 6) == 0) {
            phase_marker = strtoull(argv[i] + 6, NULL, 0) & ~(uint64_t)1;
        } else if (strncmp(argv[i], "hist=", 5) == 0) {
            char *colon = strchr(argv[i] + 5, ':');
            if (colon == NULL) {
                fprintf(stderr, "insn_count: hist needs PHASE:PATH\n");
                return -1;
            }
            hist_phase = (unsigned)strtoul(argv[i] + 5, NULL, 0);
            hist_path = strdup(colon + 1);
            hist = calloc(HIST_SPAN / 2, sizeof(*hist));
            if (hist == NULL) {
                fprintf(stderr, "insn_count: out of memory\n");
                return -1;
            }
        } else if (strncmp(argv[i], "out=", 4) == 0) {
            out_path = strdup(argv[i] + 4);
        } else {
            fprintf(stderr, "insn_count: unknown argument %s\n", argv[i]);
            return -1;
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, tb_trans);
    qemu_plugin_register_atexit_cb(id, at_exit, NULL);
    return 0;
}
