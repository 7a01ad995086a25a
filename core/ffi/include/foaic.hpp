// foaic.hpp: a header-only C++17 wrapper of foaic.h (the C interface of the foaic core).
//
// - Value types, no RAII needed: a controller or state is its C storage (FOAIC_*_SIZE bytes,
//   trivially copyable), owned by whoever holds the object; no destructor does anything.
// - Construction returns `foaic::Result<T>` (std::expected-style: `has_value()`, `value()`,
//   `error()`) or, in the overloads taking `T& out`, a `foaic::Error` code.
// - A controller exists only once its constructor succeeded (no public default constructor)
//   and a state is reset by its default constructor, so `step` takes references and cannot
//   fail: it returns the command.
// - No exceptions, no allocation, no RTTI needed; usable with -fno-exceptions -fno-rtti.
//
//     auto config = foaic::paper::foaic(FOAIC_PAPER_PLANE).value();
//     auto ctl = foaic::Foaic::create(config);
//     if (!ctl) { std::printf("%.*s: %s\n", int(ctl.error().field().size()),
//                             ctl.error().field().data(), ctl.error().message()); return; }
//     foaic::Foaic::State state;   // reset; or ctl->initial_state(f_r).value()
//     foaic::Command cmd = ctl->step(state, {f_e, x, f_r});
#ifndef FOAIC_HPP
#define FOAIC_HPP

#include <array>
#include <string_view>
#include <type_traits>

#include "foaic.h"

namespace foaic {

using Sample = FoaicSample;
using Command = FoaicCommand;
using Status = FoaicStatus;
using GuardConfig = FoaicGuardConfig;
using CicConfig = FoaicCicConfig;
using AicConfig = FoaicAicConfig;
using VicConfig = FoaicVicConfig;
using FoaicConfig = FoaicFoaicConfig;
using FoaicCoefficients = FoaicFoaicCoefficients;
using Code = FoaicCode;
using Mode = FoaicMode;
using Fault = FoaicFault;
using Supervisor = FoaicSupervisor;

/// The error of a failed call: its code and the static name of the field concerned.
class Error {
public:
    constexpr Error() noexcept : raw_{FOAIC_CODE_OK, nullptr, 0} {}
    constexpr explicit Error(FoaicError raw) noexcept : raw_(raw) {}
    /// true if this is an error (code != FOAIC_CODE_OK).
    constexpr explicit operator bool() const noexcept { return raw_.code != FOAIC_CODE_OK; }
    constexpr Code code() const noexcept { return raw_.code; }
    /// The field or parameter concerned (empty on success); static storage.
    constexpr std::string_view field() const noexcept {
        return raw_.field ? std::string_view(raw_.field, raw_.field_len) : std::string_view();
    }
    /// A static description of the code, e.g. "is not finite".
    const char *message() const noexcept { return foaic_code_message(raw_.code); }
    constexpr FoaicError raw() const noexcept { return raw_; }

private:
    FoaicError raw_;
};

/// A value or an error (std::expected-style, C++17, no exceptions). `value()` and `*` require
/// `has_value()`, as std::expected's operator* does.
template <typename T>
class Result {
    static_assert(std::is_trivially_copyable<T>::value, "foaic values are plain data");

public:
    Result(const T &value) noexcept : value_(value) {}
    Result(Error error) noexcept : value_(), error_(error) {}
    bool has_value() const noexcept { return !error_; }
    explicit operator bool() const noexcept { return has_value(); }
    const T &value() const & noexcept { return value_; }
    T &value() & noexcept { return value_; }
    const T &operator*() const & noexcept { return value_; }
    T &operator*() & noexcept { return value_; }
    const T *operator->() const noexcept { return &value_; }
    T *operator->() noexcept { return &value_; }
    Error error() const noexcept { return error_; }

private:
    T value_;
    Error error_;
};

namespace detail {
// The C functions of each controller type, found by the type.
template <typename C>
struct Api;

#define FOAIC_HPP_API(C, prefix)                                                                  \
    template <>                                                                                   \
    struct Api<C> {                                                                               \
        using State = C##State;                                                                   \
        static FoaicError reset(State *s) noexcept { return prefix##_reset(s); }                  \
        static FoaicError step(const C *c, State *s, FoaicSample x, FoaicCommand *o) noexcept {   \
            return prefix##_step(c, s, x, o);                                                     \
        }                                                                                         \
        static FoaicError initial(const C *c, float f_r, FoaicCommand *o) noexcept {              \
            return prefix##_initial_command(c, f_r, o);                                           \
        }                                                                                         \
        static FoaicError start(const C *c, float f_r, State *s) noexcept {                       \
            return prefix##_initial_state(c, f_r, s);                                             \
        }                                                                                         \
    };
#define FOAIC_HPP_API3(C, prefix)                                                                 \
    template <>                                                                                   \
    struct Api<C> {                                                                               \
        using State = C##State;                                                                   \
        static FoaicError reset(State *s) noexcept { return prefix##_reset(s); }                  \
        static FoaicError step(const C *c, State *s, const FoaicSample *x, FoaicCommand *o) noexcept { \
            return prefix##_step(c, s, x, o);                                                     \
        }                                                                                         \
        static FoaicError initial(const C *c, const float *f_r, FoaicCommand *o) noexcept {       \
            return prefix##_initial_command(c, f_r, o);                                           \
        }                                                                                         \
        static FoaicError start(const C *c, const float *f_r, State *s) noexcept {                \
            return prefix##_initial_state(c, f_r, s);                                             \
        }                                                                                         \
    };
FOAIC_HPP_API(FoaicCic, foaic_cic)
FOAIC_HPP_API(FoaicCicGuarded, foaic_cic_guarded)
FOAIC_HPP_API(FoaicAic, foaic_aic)
FOAIC_HPP_API(FoaicAicGuarded, foaic_aic_guarded)
FOAIC_HPP_API(FoaicVic, foaic_vic)
FOAIC_HPP_API(FoaicVicGuarded, foaic_vic_guarded)
FOAIC_HPP_API(FoaicFoaic, foaic_foaic)
FOAIC_HPP_API(FoaicFoaicGuarded, foaic_foaic_guarded)
FOAIC_HPP_API(FoaicFoaicMeas, foaic_foaic_meas)
FOAIC_HPP_API(FoaicFoaicMeasGuarded, foaic_foaic_meas_guarded)
FOAIC_HPP_API3(FoaicCicCartesian3, foaic_cic_cartesian3)
FOAIC_HPP_API3(FoaicCicGuardedCartesian3, foaic_cic_guarded_cartesian3)
FOAIC_HPP_API3(FoaicAicCartesian3, foaic_aic_cartesian3)
FOAIC_HPP_API3(FoaicAicGuardedCartesian3, foaic_aic_guarded_cartesian3)
FOAIC_HPP_API3(FoaicVicCartesian3, foaic_vic_cartesian3)
FOAIC_HPP_API3(FoaicVicGuardedCartesian3, foaic_vic_guarded_cartesian3)
FOAIC_HPP_API3(FoaicFoaicCartesian3, foaic_foaic_cartesian3)
FOAIC_HPP_API3(FoaicFoaicGuardedCartesian3, foaic_foaic_guarded_cartesian3)
FOAIC_HPP_API3(FoaicFoaicMeasCartesian3, foaic_foaic_meas_cartesian3)
FOAIC_HPP_API3(FoaicFoaicMeasGuardedCartesian3, foaic_foaic_meas_guarded_cartesian3)
#undef FOAIC_HPP_API
#undef FOAIC_HPP_API3
}  // namespace detail

/// The state of a controller of C type `C`: reset on construction, so always valid.
template <typename C>
class StateOf {
public:
    using Raw = typename detail::Api<C>::State;
    StateOf() noexcept { reset(); }
    /// Back to t = 0 (estimates at their initial values, at rest, guard out of its safe state).
    void reset() noexcept { (void)detail::Api<C>::reset(&raw_); }
    Raw *raw() noexcept { return &raw_; }
    const Raw *raw() const noexcept { return &raw_; }

private:
    Raw raw_;
};

/// Common part of every controller: the C storage, the step and the initial command.
template <typename C, typename Derived>
class ControllerBase {
public:
    using Raw = C;
    using State = StateOf<C>;
    const C *raw() const noexcept { return &raw_; }

protected:
    ControllerBase() noexcept : raw_() {}
    C raw_;
    template <typename>
    friend class foaic::Result;
};

/// A single-axis controller of C type `C` (`FoaicCic`, `FoaicFoaicGuarded`, ...).
template <typename C>
class Axis : public ControllerBase<C, Axis<C>> {
public:
    using State = StateOf<C>;
    /// One control sample. Cannot fail: the controller and state are valid by construction.
    Command step(State &state, const Sample &sample) const noexcept {
        Command command{};
        (void)detail::Api<C>::step(&this->raw_, state.raw(), sample, &command);
        return command;
    }
    /// The at-rest command for the desired force f_r (N); NON_FINITE("f_r") if it is not finite.
    Result<Command> initial_command(float f_r) const noexcept {
        Command command{};
        Error e(detail::Api<C>::initial(&this->raw_, f_r, &command));
        if (e) return e;
        return command;
    }
    /// The state at t = 0 for the desired force f_r (N), with the guard's first-step work done
    /// (`*_initial_state`: no step carries it); NON_FINITE("f_r") if it is not finite.
    Result<State> initial_state(float f_r) const noexcept {
        State state;
        Error e(detail::Api<C>::start(&this->raw_, f_r, state.raw()));
        if (e) return e;
        return state;
    }
    /// Builds into `out` with the C constructor `build(&out.raw_, args...)`.
    template <typename F, typename... A>
    static Error build(Axis &out, F build, A... args) noexcept {
        return Error(build(&out.raw_, args...));
    }
    template <typename F, typename... A>
    static Result<Axis> make(F build, A... args) noexcept {
        Axis out;
        Error e = Axis::build(out, build, args...);
        if (e) return e;
        return out;
    }
    C *raw_mut() noexcept { return &this->raw_; }

private:
    Axis() noexcept = default;
    template <typename>
    friend class foaic::Result;
};

/// Three decoupled axes (`FoaicFoaicCartesian3`, ...), axis order x, y, z.
template <typename C, typename AxisC>
class Cartesian3 : public ControllerBase<C, Cartesian3<C, AxisC>> {
public:
    using State = StateOf<C>;
    using Samples = std::array<Sample, 3>;
    using Commands = std::array<Command, 3>;
    Commands step(State &state, const Samples &samples) const noexcept {
        Commands commands{};
        (void)detail::Api<C>::step(&this->raw_, state.raw(), samples.data(), commands.data());
        return commands;
    }
    Result<Commands> initial_command(const std::array<float, 3> &f_r) const noexcept {
        Commands commands{};
        Error e(detail::Api<C>::initial(&this->raw_, f_r.data(), commands.data()));
        if (e) return e;
        return commands;
    }
    /// The state at t = 0 with axis i at the desired force f_r[i] (N; see `Axis::initial_state`).
    Result<State> initial_state(const std::array<float, 3> &f_r) const noexcept {
        State state;
        Error e(detail::Api<C>::start(&this->raw_, f_r.data(), state.raw()));
        if (e) return e;
        return state;
    }
    template <typename F>
    static Result<Cartesian3> make(F build, const Axis<AxisC> &x, const Axis<AxisC> &y,
                                   const Axis<AxisC> &z) noexcept {
        Cartesian3 out;
        Error e(build(&out.raw_, x.raw(), y.raw(), z.raw()));
        if (e) return e;
        return out;
    }

private:
    Cartesian3() noexcept = default;
    template <typename>
    friend class foaic::Result;
};

// ---- the strategies -------------------------------------------------------------------------

/// CIC (traditional impedance control), plain and behind the input guard.
struct Cic : Axis<FoaicCic> {
    static Result<Axis<FoaicCic>> create(const CicConfig &c) noexcept { return make(foaic_cic_new, &c); }
};
struct CicGuarded : Axis<FoaicCicGuarded> {
    static Result<Axis<FoaicCicGuarded>> create(const CicConfig &c, const GuardConfig &g) noexcept {
        return make(foaic_cic_guarded_new, &c, &g);
    }
};
/// AIC (adaptive impedance control).
struct Aic : Axis<FoaicAic> {
    static Result<Axis<FoaicAic>> create(const AicConfig &c) noexcept { return make(foaic_aic_new, &c); }
};
struct AicGuarded : Axis<FoaicAicGuarded> {
    static Result<Axis<FoaicAicGuarded>> create(const AicConfig &c, const GuardConfig &g) noexcept {
        return make(foaic_aic_guarded_new, &c, &g);
    }
};
/// VIC (adaptive variable-damping impedance control).
struct Vic : Axis<FoaicVic> {
    static Result<Axis<FoaicVic>> create(const VicConfig &c) noexcept { return make(foaic_vic_new, &c); }
};
struct VicGuarded : Axis<FoaicVicGuarded> {
    static Result<Axis<FoaicVicGuarded>> create(const VicConfig &c, const GuardConfig &g) noexcept {
        return make(foaic_vic_guarded_new, &c, &g);
    }
};

/// Bumpless retuning of `state` from `current` to `next` with the last force error `f_r − f_e`
/// (N) the controller saw.
inline Error retune(const Axis<FoaicFoaic> &current, const Axis<FoaicFoaic> &next,
                    StateOf<FoaicFoaic> &state, float last_df) noexcept {
    return Error(foaic_foaic_retune(current.raw(), next.raw(), state.raw(), last_df));
}
inline Error retune(const Axis<FoaicFoaicMeas> &current, const Axis<FoaicFoaicMeas> &next,
                    StateOf<FoaicFoaicMeas> &state, float last_df) noexcept {
    return Error(foaic_foaic_meas_retune(current.raw(), next.raw(), state.raw(), last_df));
}
/// Behind the guard, the force error comes from the guard's state (as `Guarded::retune`).
inline Error retune(const Axis<FoaicFoaicGuarded> &current, const Axis<FoaicFoaicGuarded> &next,
                    StateOf<FoaicFoaicGuarded> &state) noexcept {
    return Error(foaic_foaic_guarded_retune(current.raw(), next.raw(), state.raw()));
}
inline Error retune(const Axis<FoaicFoaicMeasGuarded> &current, const Axis<FoaicFoaicMeasGuarded> &next,
                    StateOf<FoaicFoaicMeasGuarded> &state) noexcept {
    return Error(foaic_foaic_meas_guarded_retune(current.raw(), next.raw(), state.raw()));
}

/// The supervisor of a guarded controller's state: mode, fault (`FOAIC_FAULT_NONE` until it
/// faulted), `safe_state`, and the tare's sensor bias (N). Cannot fail: the state is valid by
/// construction. The Cartesian overloads give one per axis (x, y, z).
#define FOAIC_HPP_SUPERVISOR(C, prefix)                                      \
    inline Supervisor supervisor(const StateOf<C> &state) noexcept {         \
        Supervisor s{};                                                      \
        (void)prefix##_supervisor(state.raw(), &s);                          \
        return s;                                                            \
    }
#define FOAIC_HPP_SUPERVISOR3(C, prefix)                                     \
    inline std::array<Supervisor, 3> supervisor(const StateOf<C> &state) noexcept { \
        std::array<Supervisor, 3> s{};                                       \
        (void)prefix##_supervisor(state.raw(), s.data());                    \
        return s;                                                            \
    }
FOAIC_HPP_SUPERVISOR(FoaicCicGuarded, foaic_cic_guarded)
FOAIC_HPP_SUPERVISOR(FoaicAicGuarded, foaic_aic_guarded)
FOAIC_HPP_SUPERVISOR(FoaicVicGuarded, foaic_vic_guarded)
FOAIC_HPP_SUPERVISOR(FoaicFoaicGuarded, foaic_foaic_guarded)
FOAIC_HPP_SUPERVISOR(FoaicFoaicMeasGuarded, foaic_foaic_meas_guarded)
FOAIC_HPP_SUPERVISOR3(FoaicCicGuardedCartesian3, foaic_cic_guarded_cartesian3)
FOAIC_HPP_SUPERVISOR3(FoaicAicGuardedCartesian3, foaic_aic_guarded_cartesian3)
FOAIC_HPP_SUPERVISOR3(FoaicVicGuardedCartesian3, foaic_vic_guarded_cartesian3)
FOAIC_HPP_SUPERVISOR3(FoaicFoaicGuardedCartesian3, foaic_foaic_guarded_cartesian3)
FOAIC_HPP_SUPERVISOR3(FoaicFoaicMeasGuardedCartesian3, foaic_foaic_meas_guarded_cartesian3)
#undef FOAIC_HPP_SUPERVISOR
#undef FOAIC_HPP_SUPERVISOR3

/// FOAIC (N = 5), the paper's controller; `FoaicMeas`: derivative on the measured force.
struct Foaic : Axis<FoaicFoaic> {
    static Result<Axis<FoaicFoaic>> create(const FoaicConfig &c) noexcept { return make(foaic_foaic_new, &c); }
    /// The design-off-target path: from precomputed coefficients, no f64 design maths linked.
    static Result<Axis<FoaicFoaic>> from_coefficients(const FoaicCoefficients &c) noexcept {
        return make(foaic_foaic_from_coefficients, &c);
    }
    static FoaicCoefficients coefficients(const Axis<FoaicFoaic> &controller) noexcept {
        FoaicCoefficients c{};
        (void)foaic_foaic_coefficients(controller.raw(), &c);
        return c;
    }
};
struct FoaicGuarded : Axis<FoaicFoaicGuarded> {
    static Result<Axis<FoaicFoaicGuarded>> create(const FoaicConfig &c, const GuardConfig &g) noexcept {
        return make(foaic_foaic_guarded_new, &c, &g);
    }
    static Result<Axis<FoaicFoaicGuarded>> from_coefficients(const FoaicCoefficients &c,
                                                             const GuardConfig &g) noexcept {
        return make(foaic_foaic_guarded_from_coefficients, &c, &g);
    }
};
struct FoaicMeas : Axis<FoaicFoaicMeas> {
    static Result<Axis<FoaicFoaicMeas>> create(const FoaicConfig &c) noexcept {
        return make(foaic_foaic_meas_new, &c);
    }
    static Result<Axis<FoaicFoaicMeas>> from_coefficients(const FoaicCoefficients &c) noexcept {
        return make(foaic_foaic_meas_from_coefficients, &c);
    }
    static FoaicCoefficients coefficients(const Axis<FoaicFoaicMeas> &controller) noexcept {
        FoaicCoefficients c{};
        (void)foaic_foaic_meas_coefficients(controller.raw(), &c);
        return c;
    }
};
struct FoaicMeasGuarded : Axis<FoaicFoaicMeasGuarded> {
    static Result<Axis<FoaicFoaicMeasGuarded>> create(const FoaicConfig &c, const GuardConfig &g) noexcept {
        return make(foaic_foaic_meas_guarded_new, &c, &g);
    }
    static Result<Axis<FoaicFoaicMeasGuarded>> from_coefficients(const FoaicCoefficients &c,
                                                                 const GuardConfig &g) noexcept {
        return make(foaic_foaic_meas_guarded_from_coefficients, &c, &g);
    }
};

/// Three-axis forms, built from three constructed single-axis controllers.
#define FOAIC_HPP_CARTESIAN(Name, C, AxisC, fn)                                                    \
    struct Name : Cartesian3<C, AxisC> {                                                           \
        static Result<Cartesian3<C, AxisC>> create(const Axis<AxisC> &x, const Axis<AxisC> &y,     \
                                                   const Axis<AxisC> &z) noexcept {                \
            return make(fn, x, y, z);                                                              \
        }                                                                                          \
    };
FOAIC_HPP_CARTESIAN(CicCartesian3, FoaicCicCartesian3, FoaicCic, foaic_cic_cartesian3_new)
FOAIC_HPP_CARTESIAN(CicGuardedCartesian3, FoaicCicGuardedCartesian3, FoaicCicGuarded, foaic_cic_guarded_cartesian3_new)
FOAIC_HPP_CARTESIAN(AicCartesian3, FoaicAicCartesian3, FoaicAic, foaic_aic_cartesian3_new)
FOAIC_HPP_CARTESIAN(AicGuardedCartesian3, FoaicAicGuardedCartesian3, FoaicAicGuarded, foaic_aic_guarded_cartesian3_new)
FOAIC_HPP_CARTESIAN(VicCartesian3, FoaicVicCartesian3, FoaicVic, foaic_vic_cartesian3_new)
FOAIC_HPP_CARTESIAN(VicGuardedCartesian3, FoaicVicGuardedCartesian3, FoaicVicGuarded, foaic_vic_guarded_cartesian3_new)
FOAIC_HPP_CARTESIAN(FoaicCartesian3, FoaicFoaicCartesian3, FoaicFoaic, foaic_foaic_cartesian3_new)
FOAIC_HPP_CARTESIAN(FoaicGuardedCartesian3, FoaicFoaicGuardedCartesian3, FoaicFoaicGuarded,
                    foaic_foaic_guarded_cartesian3_new)
FOAIC_HPP_CARTESIAN(FoaicMeasCartesian3, FoaicFoaicMeasCartesian3, FoaicFoaicMeas, foaic_foaic_meas_cartesian3_new)
FOAIC_HPP_CARTESIAN(FoaicMeasGuardedCartesian3, FoaicFoaicMeasGuardedCartesian3, FoaicFoaicMeasGuarded,
                    foaic_foaic_meas_guarded_cartesian3_new)
#undef FOAIC_HPP_CARTESIAN

/// No new sample arrived in this period: the supervisor's missed-sample rule (coast, hold,
/// then the faulted retraction; see `foaic_foaic_guarded_missed`). Guarded controllers only;
/// cannot fail: the controller and state are valid by construction.
#define FOAIC_HPP_MISSED(C, fn)                                                                    \
    inline Command missed(const Axis<C> &controller, StateOf<C> &state) noexcept {                \
        Command command{};                                                                         \
        (void)fn(controller.raw(), state.raw(), &command);                                         \
        return command;                                                                            \
    }
#define FOAIC_HPP_MISSED3(C, AxisC, fn)                                                            \
    inline std::array<Command, 3> missed(const Cartesian3<C, AxisC> &controller,                   \
                                         StateOf<C> &state) noexcept {                             \
        std::array<Command, 3> commands{};                                                         \
        (void)fn(controller.raw(), state.raw(), commands.data());                                  \
        return commands;                                                                           \
    }
FOAIC_HPP_MISSED(FoaicCicGuarded, foaic_cic_guarded_missed)
FOAIC_HPP_MISSED(FoaicAicGuarded, foaic_aic_guarded_missed)
FOAIC_HPP_MISSED(FoaicVicGuarded, foaic_vic_guarded_missed)
FOAIC_HPP_MISSED(FoaicFoaicGuarded, foaic_foaic_guarded_missed)
FOAIC_HPP_MISSED(FoaicFoaicMeasGuarded, foaic_foaic_meas_guarded_missed)
FOAIC_HPP_MISSED3(FoaicCicGuardedCartesian3, FoaicCicGuarded, foaic_cic_guarded_cartesian3_missed)
FOAIC_HPP_MISSED3(FoaicAicGuardedCartesian3, FoaicAicGuarded, foaic_aic_guarded_cartesian3_missed)
FOAIC_HPP_MISSED3(FoaicVicGuardedCartesian3, FoaicVicGuarded, foaic_vic_guarded_cartesian3_missed)
FOAIC_HPP_MISSED3(FoaicFoaicGuardedCartesian3, FoaicFoaicGuarded, foaic_foaic_guarded_cartesian3_missed)
FOAIC_HPP_MISSED3(FoaicFoaicMeasGuardedCartesian3, FoaicFoaicMeasGuarded,
                  foaic_foaic_meas_guarded_cartesian3_missed)
#undef FOAIC_HPP_MISSED
#undef FOAIC_HPP_MISSED3

/// The paper's presets (Section 5.2), as in foaic.h.
namespace paper {
inline FoaicImpedanceConfig impedance() noexcept { return foaic_paper_impedance(); }
inline FoaicEstimatorConfig estimator() noexcept { return foaic_paper_estimator(); }
inline CicConfig cic() noexcept { return foaic_paper_cic(); }
inline AicConfig aic() noexcept { return foaic_paper_aic(); }
inline VicConfig vic() noexcept { return foaic_paper_vic(); }
inline GuardConfig guard() noexcept { return foaic_paper_guard(); }
inline FoaicOverloadConfig overload() noexcept { return foaic_paper_overload(); }
inline FoaicRetractionConfig retraction() noexcept { return foaic_paper_retraction(); }
inline FoaicMissedConfig missed() noexcept { return foaic_paper_missed(); }
inline FoaicShapingConfig shaping() noexcept { return foaic_paper_shaping(); }
inline FoaicTareConfig tare() noexcept { return foaic_paper_tare(); }
constexpr float force_low_pass = FOAIC_PAPER_FORCE_LOW_PASS;
inline Result<FoaicFopidConfig> fopid(FoaicPaperSurface surface) noexcept {
    FoaicFopidConfig c{};
    Error e(foaic_paper_fopid(surface, &c));
    if (e) return e;
    return c;
}
inline Result<FoaicConfig> foaic(FoaicPaperSurface surface) noexcept {
    FoaicConfig c{};
    Error e(foaic_paper_foaic(surface, &c));
    if (e) return e;
    return c;
}
}  // namespace paper

}  // namespace foaic

#endif
