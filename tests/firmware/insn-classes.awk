# insn-classes.awk: breaks an instruction-count histogram down by instruction class and by
# function. Usage:
#   awk -v calls=N -f insn-classes.awk HIST DISASSEMBLY
# HIST: `ADDR COUNT` lines (hex, decimal) from the insn_count plugin's hist= option.
# DISASSEMBLY: `llvm-objdump -d --no-show-raw-insn --demangle` of the same ELF.
# Prints, per control step (counts divided by `calls`), a `total` line, then one `N class NAME`
# line per instruction class and one `N function NAME` line per function, largest first.
# Arithmetic floating-point operations an FP instruction performs: multiply-accumulate forms do
# two (VMLA/VMLS on Cortex-M4 round after the multiply and after the add, like a separate
# multiply and add); sign operations (VNEG, VABS) and conversions do none.
function flops(m) {
    if (m ~ /^v(n?mla|n?mls|fma|fms|fnma|fnms)/) return 2
    if (m ~ /^v(add|sub|mul|nmul|div|sqrt)/) return 1
    return 0
}
function classify(m) {
    if (m ~ /^v(add|sub|mul|div|mla|mls|fma|fms|nmul|nmla|nmls|neg|abs|sqrt|cvt|max|min|sel|rint)/) return "fp-arith"
    if (m ~ /^v(cmp|mrs)/) return "fp-compare"
    if (m ~ /^v(ldr|str|ldm|stm|push|pop)/) return "fp-load-store"
    if (m ~ /^vmov/) return "fp-move"
    if (m ~ /^(ldr|str|ldm|stm|push|pop)/) return "int-load-store"
    if (m ~ /^(b|bl|blx|bx|cbz|cbnz|it|tbb|tbh)($|[a-z.])/ && m !~ /^(bic|bfi|bfc)/) return "branch-it"
    return "int-alu"
}
FNR == NR { count[$1] = $2; next }
/^[0-9a-f]+ </ {
    fn = $0
    sub(/^[0-9a-f]+ </, "", fn)
    sub(/>:$/, "", fn)
    next
}
/^ +[0-9a-f]+:/ {
    a = $1
    sub(/:$/, "", a)
    if (!(a in count)) next
    n = count[a]
    cls[classify($2)] += n
    fl += n * flops($2)
    if ($2 ~ /^vdiv/) dv += n
    if ($2 ~ /^vcmp/) cmpf += n
    fun[fn] += n
    total += n
}
END {
    if (calls <= 0) calls = 1
    printf "%8.1f total\n", total / calls
    if (fl > 0) printf "%8.1f flops (executed FP adds, subtracts, multiplies, divides; %.1f divides; %.1f FP compares besides)\n", fl / calls, dv / calls, cmpf / calls
    for (c in cls) printf "%8.1f class %s\n", cls[c] / calls, c | "sort -rn"
    close("sort -rn")
    for (f in fun) printf "%8.1f function %s\n", fun[f] / calls, f | "sort -rn"
    close("sort -rn")
}
