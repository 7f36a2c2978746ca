/* FMI 3.0 lifecycle driver for valgrind, the counterpart of leakcheck.c: loads the release
 * library with dlopen (LoadLibrary on Windows: library.h), as an importer does, and runs
 * fmi3InstantiateCoSimulation / configure (the UInt64 structural parameters) / initialize / step / get-set (Float64 and the
 * deflection_u3 array, Int32, Int64 enumeration, Boolean, time) / get,
 * overwrite, set, free, serialize, deserialize FMU states / directional and adjoint
 * derivatives / variable dependencies / reset / free cycles, error paths included: wrong
 * token, eventModeUsed, Model Exchange and Scheduled Execution, wrong call order and refused
 * functions (each fmi3Error enters Terminated, left by fmi3Reset or fmi3SetFMUState), wrong
 * types and counts, NULL arguments, a discarded step, corrupt and truncated blobs, a handle
 * of another instance, a serialized state of other parameters into another instance, freeing
 * with states still allocated. Value references and the instantiationToken are read from the
 * FMI 3 modelDescription.xml. With FlexSpacecraft's (modelDescription/flexspacecraft/fmi3/) the
 * cycles are FlexSpacecraft's instead (spacecraft_cycle).
 *   leakcheck3 <path/to/libflexplate.so> <path/to/fmi3/modelDescription.xml> [cycles]
 * Exit 0 when every call returned what it should. */
#include "library.h"
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *I;
typedef void *S;
typedef int St;
typedef unsigned VR;
typedef void (*LogMessage)(void *env, St status, const char *category, const char *message);

static int messages, errors_logged, env_mismatch;
static int env_marker;
static void log_message(void *env, St status, const char *category, const char *message) {
    if (env != &env_marker) env_mismatch++;
    messages++;
    if (status >= 3) errors_logged++;
    if (getenv("LEAKCHECK_VERBOSE")) fprintf(stderr, "[%d %s] %s\n", status, category, message);
}

#define F(ret, name, ...) static ret (*name)(__VA_ARGS__);
F(I, fmi3InstantiateCoSimulation, const char *, const char *, const char *, bool, bool, bool, bool,
  const VR *, size_t, void *, LogMessage, void *)
F(I, fmi3InstantiateModelExchange, const char *, const char *, const char *, bool, bool, void *,
  LogMessage)
F(I, fmi3InstantiateScheduledExecution, const char *, const char *, const char *, bool, bool,
  void *, LogMessage, void *, void *, void *)
F(void, fmi3FreeInstance, I)
F(St, fmi3SetDebugLogging, I, bool, size_t, const char *const *)
F(St, fmi3EnterInitializationMode, I, bool, double, double, bool, double)
F(St, fmi3ExitInitializationMode, I)
F(St, fmi3Terminate, I)
F(St, fmi3Reset, I)
F(St, fmi3GetFloat64, I, const VR *, size_t, double *, size_t)
F(St, fmi3SetFloat64, I, const VR *, size_t, const double *, size_t)
F(St, fmi3GetInt32, I, const VR *, size_t, int32_t *, size_t)
F(St, fmi3SetInt32, I, const VR *, size_t, const int32_t *, size_t)
F(St, fmi3GetUInt64, I, const VR *, size_t, uint64_t *, size_t)
F(St, fmi3SetUInt64, I, const VR *, size_t, const uint64_t *, size_t)
F(St, fmi3EnterConfigurationMode, I)
F(St, fmi3ExitConfigurationMode, I)
F(St, fmi3GetInt64, I, const VR *, size_t, int64_t *, size_t)
F(St, fmi3SetInt64, I, const VR *, size_t, const int64_t *, size_t)
F(St, fmi3GetBoolean, I, const VR *, size_t, bool *, size_t)
F(St, fmi3SetBoolean, I, const VR *, size_t, const bool *, size_t)
F(St, fmi3GetFloat32, I, const VR *, size_t, float *, size_t)
F(St, fmi3GetString, I, const VR *, size_t, const char **, size_t)
F(St, fmi3GetBinary, I, const VR *, size_t, size_t *, const uint8_t **, size_t)
F(St, fmi3GetClock, I, const VR *, size_t, bool *)
F(St, fmi3GetNumberOfVariableDependencies, I, VR, size_t *)
F(St, fmi3GetVariableDependencies, I, VR, size_t *, VR *, size_t *, int *, size_t)
F(St, fmi3GetFMUState, I, S *)
F(St, fmi3SetFMUState, I, S)
F(St, fmi3FreeFMUState, I, S *)
F(St, fmi3SerializedFMUStateSize, I, S, size_t *)
F(St, fmi3SerializeFMUState, I, S, uint8_t *, size_t)
F(St, fmi3DeserializeFMUState, I, const uint8_t *, size_t, S *)
F(St, fmi3GetDirectionalDerivative, I, const VR *, size_t, const VR *, size_t, const double *,
  size_t, double *, size_t)
F(St, fmi3GetAdjointDerivative, I, const VR *, size_t, const VR *, size_t, const double *,
  size_t, double *, size_t)
F(St, fmi3GetOutputDerivatives, I, const VR *, size_t, const int32_t *, double *, size_t)
F(St, fmi3DoStep, I, double, double, bool, bool *, bool *, bool *, double *)
F(St, fmi3EnterEventMode, I)
F(St, fmi3UpdateDiscreteStates, I, bool *, bool *, bool *, bool *, bool *, double *)
F(St, fmi3GetIntervalDecimal, I, const VR *, size_t, double *, int *)

static char *xml;
static char token[128];
static VR vr(const char *name) {
    char pat[128];
    snprintf(pat, sizeof pat, "name=\"%s\" valueReference=\"", name);
    char *p = strstr(xml, pat);
    if (!p) { fprintf(stderr, "no variable %s\n", name); exit(2); }
    return (VR)strtoul(p + strlen(pat), NULL, 10);
}

static int failures;
#define EXPECT(call, want) do { St s_ = (call); if (s_ != (want)) { \
    fprintf(stderr, "line %d: %s returned %d, expected %d\n", __LINE__, #call, s_, want); failures++; } } while (0)
#define EXPECT_OK_OR_WARN(call) do { St s_ = (call); if (s_ > 1) { \
    fprintf(stderr, "line %d: %s returned %d\n", __LINE__, #call, s_); failures++; } } while (0)
#define CHECK(cond) do { if (!(cond)) { \
    fprintf(stderr, "line %d: %s does not hold\n", __LINE__, #cond); failures++; } } while (0)

static I instantiate(const char *tok, bool event_mode) {
    return fmi3InstantiateCoSimulation("leakcheck3", tok, "file:///tmp/", false, true, event_mode,
                                       false, NULL, 0, &env_marker, log_message, NULL);
}

/* The structural parameters, in Configuration Mode. */
static void mesh(I c, uint64_t nl, uint64_t nw) {
    VR v[2] = {vr("n_elements_length"), vr("n_elements_width")};
    uint64_t n[2] = {nl, nw};
    EXPECT(fmi3EnterConfigurationMode(c), 0);
    EXPECT(fmi3SetUInt64(c, v, 2, n, 2), 0);
    EXPECT(fmi3ExitConfigurationMode(c), 0);
}

static void set(I c, const char *name, double x, St want) {
    VR v = vr(name);
    EXPECT(fmi3SetFloat64(c, &v, 1, &x, 1), want);
}

static St step(I c, double t, double h) {
    bool event = true, terminate = true, early = true;
    double last = NAN;
    St s = fmi3DoStep(c, t, h, false, &event, &terminate, &early, &last);
    if (s <= 2 && (event || terminate || early || !isfinite(last))) {
        fprintf(stderr, "fmi3DoStep(%g, %g): flags %d %d %d, lastSuccessfulTime %g\n", t, h, event,
                terminate, early, last);
        failures++;
    }
    return s;
}

static void cycle(int k) {
    /* refused instantiations: NULL, nothing allocated */
    CHECK(instantiate("{00000000-0000-0000-0000-000000000000}", false) == NULL);
    CHECK(instantiate(NULL, false) == NULL);
    CHECK(instantiate(token, true) == NULL); /* eventModeUsed: no Event Mode */
    CHECK(fmi3InstantiateModelExchange("me", token, NULL, false, true, &env_marker, log_message) == NULL);
    CHECK(fmi3InstantiateScheduledExecution("se", token, NULL, false, true, &env_marker, log_message,
                                            NULL, NULL, NULL) == NULL);
    VR one = 0;
    CHECK(fmi3InstantiateCoSimulation("leakcheck3", token, NULL, false, false, false, true, &one, 1,
                                      &env_marker, log_message, NULL) == NULL);

    I c = instantiate(token, false);
    if (!c) { failures++; return; }
    const char *cats[] = {"logEvents", "logStatusError"};
    EXPECT(fmi3SetDebugLogging(c, true, 2, cats), 0);
    /* wrong call order: fmi3Error, Terminated, left by fmi3Reset */
    EXPECT(step(c, 0, 0.01), 3);
    EXPECT(fmi3ExitInitializationMode(c), 3);
    EXPECT(fmi3SetFloat64(c, NULL, 0, NULL, 0), 3); /* Terminated: no set */
    EXPECT(fmi3Reset(c), 0);
    /* NULL arguments, wrong types and counts, types without variables, refused functions */
    EXPECT(fmi3GetFloat64(c, NULL, 2, NULL, 2), 3);
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3GetFMUState(c, NULL), 3);
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3FreeFMUState(c, NULL), 0);
    EXPECT(step(NULL, 0, 0.01), 3);
    VR nl = vr("n_elements_length"), w2 = vr("omega_2"), disc = vr("discretization");
    VR ds = vr("dynamic_stiffening"), tip = vr("tip_u3"), timevr = vr("time");
    double x = 1.0;
    EXPECT(fmi3SetFloat64(c, &nl, 1, &x, 1), 3); /* UInt64 as Float64 */
    EXPECT(fmi3Reset(c), 0);
    double two[2] = {1, 2};
    EXPECT(fmi3SetFloat64(c, &w2, 1, two, 2), 3); /* nValues != nValueReferences */
    EXPECT(fmi3Reset(c), 0);
    float f32 = 0;
    EXPECT(fmi3GetFloat32(c, &w2, 1, &f32, 1), 3);
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3GetFloat32(c, NULL, 0, NULL, 0), 0);
    const char *str = NULL;
    EXPECT(fmi3GetString(c, &w2, 1, &str, 1), 3);
    EXPECT(fmi3Reset(c), 0);
    size_t bsize = 0;
    const uint8_t *bin = NULL;
    EXPECT(fmi3GetBinary(c, &w2, 1, &bsize, &bin, 1), 3);
    EXPECT(fmi3Reset(c), 0);
    bool clk = false;
    EXPECT(fmi3GetClock(c, &w2, 1, &clk), 3);
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3EnterEventMode(c), 3);
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3ExitConfigurationMode(c), 3); /* not in Configuration Mode */
    EXPECT(fmi3Reset(c), 0);
    double iv = 0;
    int q = 0;
    EXPECT(fmi3GetIntervalDecimal(c, &one, 1, &iv, &q), 3);
    EXPECT(fmi3Reset(c), 0);
    bool b6[5];
    double net = 0;
    EXPECT(fmi3UpdateDiscreteStates(c, b6, b6 + 1, b6 + 2, b6 + 3, b6 + 4, &net), 3);
    EXPECT(fmi3Reset(c), 0);
    /* derivatives before initialization: refused */
    double seed = 1, sens = 0;
    EXPECT(fmi3GetDirectionalDerivative(c, &tip, 1, &w2, 1, &seed, 1, &sens, 1), 3);
    EXPECT(fmi3Reset(c), 0);

    /* bad parameter: refused at fmi3ExitInitializationMode, then fixed */
    mesh(c, 4, 2);
    set(c, "thickness", -1.0, 0);
    EXPECT(fmi3EnterInitializationMode(c, false, 0, 0, true, 100.0), 0);
    EXPECT(fmi3ExitInitializationMode(c), 3);
    EXPECT(fmi3Reset(c), 0);
    mesh(c, 4, 2);
    set(c, "omega_2", 2.0 + k, 0);
    int64_t d = 1;
    EXPECT(fmi3SetInt64(c, &disc, 1, &d, 1), 0);
    int64_t dbig = (int64_t)1 << 40;
    EXPECT(fmi3SetInt64(c, &disc, 1, &dbig, 1), 3); /* not an item */
    EXPECT(fmi3Reset(c), 0);
    mesh(c, 4, 2);
    set(c, "omega_2", 2.0 + k, 0);
    bool yes = true;
    EXPECT(fmi3SetBoolean(c, &ds, 1, &yes, 1), 0);
    EXPECT(fmi3EnterInitializationMode(c, true, 1e-6, 0, false, 0), 0);
    EXPECT(fmi3GetDirectionalDerivative(c, &tip, 1, &w2, 1, &seed, 1, &sens, 1), 0);
    EXPECT(fmi3ExitInitializationMode(c), 0);

    /* NaN input refused (Terminated), stepping goes on from a state saved before */
    S s0 = NULL;
    EXPECT(fmi3GetFMUState(c, &s0), 0);
    set(c, "omega_1", NAN, 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    set(c, "omega_1", INFINITY, 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    double t = 0, h = 0.01;
    for (int i = 0; i < 20; i++, t += h) EXPECT_OK_OR_WARN(step(c, t, h));
    /* getters: outputs, time, Int32, the enumeration, Boolean */
    VR outs[3] = {tip, timevr, w2};
    double ov[3] = {NAN, NAN, NAN};
    EXPECT(fmi3GetFloat64(c, outs, 3, ov, 3), 0);
    CHECK(isfinite(ov[0]) && fabs(ov[1] - t) < 1e-9 && ov[2] == 2.0 + k);
    uint64_t n64 = 0;
    EXPECT(fmi3GetUInt64(c, &nl, 1, &n64, 1), 0);
    CHECK(n64 == 4);
    /* the array output: 4 x 2 elements, 4 corners each */
    VR u3 = vr("deflection_u3");
    double corners[32];
    EXPECT(fmi3GetFloat64(c, &u3, 1, corners, 32), 0);
    CHECK(corners[0] == 0.0 && isfinite(corners[31]));
    int64_t d64 = 0;
    EXPECT(fmi3GetInt64(c, &disc, 1, &d64, 1), 0);
    CHECK(d64 == 1);
    bool bv = false;
    EXPECT(fmi3GetBoolean(c, &ds, 1, &bv, 1), 0);
    CHECK(bv);
    /* variable dependencies of an output that feeds through */
    VR rf = vr("root_force_1");
    size_t nd = 0;
    EXPECT(fmi3GetNumberOfVariableDependencies(c, rf, &nd), 0);
    if (nd > 0 && nd < 1000) {
        size_t *e1 = malloc(nd * sizeof *e1), *e2 = malloc(nd * sizeof *e2);
        VR *ind = malloc(nd * sizeof *ind);
        int *kinds = malloc(nd * sizeof *kinds);
        EXPECT(fmi3GetVariableDependencies(c, rf, e1, ind, e2, kinds, nd), 0);
        EXPECT(fmi3GetVariableDependencies(c, rf, e1, ind, e2, kinds, nd - 1), 3);
        EXPECT(fmi3SetFMUState(c, s0), 0); /* leaves Terminated (to the saved state) */
        free(e1); free(e2); free(ind); free(kinds);
        for (int i = 0; i < 20; i++) EXPECT_OK_OR_WARN(step(c, i * h, h));
    } else failures++;
    /* derivatives: directional, adjoint, a non-input known refused */
    VR unknowns[2] = {tip, rf}, knowns[2] = {w2, vr("omega_1")};
    double seeds[2] = {1, 0.5}, sv[2] = {NAN, NAN};
    EXPECT(fmi3GetDirectionalDerivative(c, unknowns, 2, knowns, 2, seeds, 2, sv, 2), 0);
    CHECK(isfinite(sv[0]) && isfinite(sv[1]));
    EXPECT(fmi3GetAdjointDerivative(c, unknowns, 2, knowns, 2, seeds, 2, sv, 2), 0);
    CHECK(isfinite(sv[0]) && isfinite(sv[1]));
    EXPECT(fmi3GetDirectionalDerivative(c, unknowns, 2, &nl, 1, seeds, 1, sv, 2), 3);
    int32_t order = 1;
    EXPECT(fmi3GetOutputDerivatives(c, &tip, 1, &order, sv, 1), 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    for (int i = 0; i < 20; i++) EXPECT_OK_OR_WARN(step(c, i * h, h));

    EXPECT(fmi3GetFMUState(c, &s0), 0); /* overwrite in place */
    EXPECT(step(c, t, 0.0), 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    EXPECT(step(c, t, -1.0), 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    EXPECT(step(c, t, NAN), 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    EXPECT(step(c, t + 5.0, h), 3);
    EXPECT(fmi3SetFMUState(c, s0), 0);
    /* a step too long for the internal steps: fmi3Discard, still in Step Mode at t */
    bool event, terminate, early;
    double last = NAN;
    EXPECT(fmi3DoStep(c, t, 1e8, false, &event, &terminate, &early, &last), 2);
    CHECK(fabs(last - t) < 1e-9);
    EXPECT_OK_OR_WARN(step(c, t, h));
    EXPECT(fmi3SetFMUState(c, s0), 0);
    EXPECT(fmi3FreeFMUState(c, &s0), 0);
    CHECK(s0 == NULL);

    /* states: get, overwrite, set, serialize, deserialize (good, corrupt, truncated) */
    S s1 = NULL, s2 = NULL, s3 = NULL, leftover = NULL;
    EXPECT(fmi3GetFMUState(c, &s1), 0);
    EXPECT_OK_OR_WARN(step(c, t, h)); t += h;
    EXPECT(fmi3GetFMUState(c, &s1), 0);
    EXPECT(fmi3GetFMUState(c, &s2), 0);
    size_t size = 0;
    EXPECT(fmi3SerializedFMUStateSize(c, s1, &size), 0);
    uint8_t *buf = malloc(size);
    EXPECT(fmi3SerializeFMUState(c, s1, buf, size), 0);
    EXPECT(fmi3SerializeFMUState(c, s1, buf, size - 1), 3);
    EXPECT(fmi3DeserializeFMUState(c, buf, size, &s3), 0);
    EXPECT(fmi3SetFMUState(c, s3), 0);
    buf[size / 2] ^= 0x55;
    S bad = NULL;
    EXPECT(fmi3DeserializeFMUState(c, buf, size, &bad), 3);
    EXPECT(fmi3DeserializeFMUState(c, buf, 7, &bad), 3);
    EXPECT(fmi3SetFMUState(c, s2), 0);
    free(buf);
    EXPECT(fmi3FreeFMUState(c, &s2), 0);
    S stale = s1;
    EXPECT(fmi3FreeFMUState(c, &s1), 0);
    EXPECT(fmi3SetFMUState(c, stale), 3); /* freed: refused, not dereferenced */
    EXPECT(fmi3SetFMUState(c, s3), 0);
    EXPECT(fmi3GetFMUState(c, &leftover), 0); /* freed with the instance */

    /* another instance, with other parameters: the handle is refused, the serialized state
     * accepted (the plate is rebuilt from the state's parameters) */
    I other = instantiate(token, false);
    mesh(other, 6, 2);
    EXPECT(fmi3EnterInitializationMode(other, false, 0, 0, false, 0), 0);
    EXPECT(fmi3ExitInitializationMode(other), 0);
    EXPECT(fmi3SetFMUState(other, leftover), 3);
    EXPECT(fmi3SerializedFMUStateSize(c, leftover, &size), 0);
    buf = malloc(size);
    EXPECT(fmi3SerializeFMUState(c, leftover, buf, size), 0);
    S foreign = NULL;
    EXPECT(fmi3DeserializeFMUState(other, buf, size, &foreign), 0);
    EXPECT(fmi3SetFMUState(other, foreign), 0);
    EXPECT_OK_OR_WARN(step(other, t, h));
    buf[size / 2] ^= 0x55;
    EXPECT(fmi3DeserializeFMUState(other, buf, size, &foreign), 3);
    free(buf);
    fmi3FreeInstance(other); /* with `foreign` still allocated */

    EXPECT(fmi3SetFMUState(c, leftover), 0);
    EXPECT(fmi3Terminate(c), 0);
    EXPECT(step(c, t, h), 3);
    EXPECT(fmi3GetFloat64(c, &tip, 1, ov, 1), 0); /* getters stay in Terminated */
    EXPECT(fmi3Reset(c), 0);

    /* a second run after fmi3Reset, terminated normally */
    mesh(c, 3, 2);
    EXPECT(fmi3EnterInitializationMode(c, false, 0, 0, false, 0), 0);
    EXPECT(fmi3ExitInitializationMode(c), 0);
    for (int i = 0; i < 10; i++) EXPECT_OK_OR_WARN(step(c, i * h, h));
    S kept = NULL;
    EXPECT(fmi3GetFMUState(c, &kept), 0);
    EXPECT(fmi3Terminate(c), 0);
    fmi3FreeInstance(c); /* with `kept` and `leftover` still allocated */
    fmi3FreeInstance(NULL);
}

/* FlexSpacecraft (its instantiationToken, modelDescription/flexspacecraft/fmi3/): no array and no
 * structural parameter, so the mesh is Int32 and set in Instantiated; bad parameters, torque and
 * force steps, Int32/Int64/Boolean, dependencies, the refused derivatives, states into a fresh
 * instance and back, corrupt blobs, a discarded step, freeing with states allocated. */
static void small_spacecraft(I c) {
    VR v[2] = {vr("n_elements_length"), vr("n_elements_width")};
    int32_t n[2] = {2, 2};
    uint64_t u[2] = {2, 2};
    EXPECT(fmi3SetInt32(c, v, 2, n, 2), 0);
    CHECK(fmi3SetUInt64(c, v, 2, u, 2) == 3); /* not UInt64: fmi3Error, enters Terminated */
    EXPECT(fmi3Reset(c), 0);
    EXPECT(fmi3SetInt32(c, v, 2, n, 2), 0);
}

static void spacecraft_cycle(int k) {
    if (instantiate("{00000000-0000-0000-0000-000000000000}", false) != NULL) failures++;
    if (instantiate(token, true) != NULL) failures++; /* eventModeUsed */
    I c = instantiate(token, false);
    if (!c) { failures++; return; }
    /* Configuration Mode is allowed (nothing to configure), then bad parameters */
    EXPECT(fmi3EnterConfigurationMode(c), 0);
    EXPECT(fmi3ExitConfigurationMode(c), 0);
    small_spacecraft(c);
    set(c, "hub_inertia_12", 6.0, 0);
    EXPECT(fmi3EnterInitializationMode(c, false, 0, 0, false, 0), 0);
    EXPECT(fmi3ExitInitializationMode(c), 3);
    EXPECT(fmi3Reset(c), 0);
    small_spacecraft(c);
    VR np = vr("n_plates");
    int32_t five = 5;
    EXPECT(fmi3SetInt32(c, &np, 1, &five, 1), 0);
    EXPECT(fmi3EnterInitializationMode(c, false, 0, 0, false, 0), 0);
    EXPECT(fmi3ExitInitializationMode(c), 3);
    EXPECT(fmi3Reset(c), 0);
    set(c, "torque_1", NAN, 3);
    EXPECT(fmi3Reset(c), 0);
    /* torque and force steps from a start spin, three plates */
    small_spacecraft(c);
    int32_t three = 3;
    EXPECT(fmi3SetInt32(c, &np, 1, &three, 1), 0);
    set(c, "omega_start_3", 0.1 * k, 0);
    EXPECT(fmi3EnterInitializationMode(c, false, 0, 0, false, 0), 0);
    EXPECT(fmi3ExitInitializationMode(c), 0);
    double t = 0, h = 0.01, out[4];
    VR ov[4] = {vr("omega_2"), vr("domega_2"), vr("total_energy"), 1000000 /* time */};
    for (int i = 0; i < 10; i++, t += h) {
        set(c, "torque_2", i < 5 ? 1.0 : -1.0, 0);
        set(c, "force_1", i < 5 ? 10.0 : 0.0, 0);
        EXPECT_OK_OR_WARN(step(c, t, h));
        EXPECT(fmi3GetFloat64(c, ov, 4, out, 4), 0);
        CHECK(isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]) && fabs(out[3] - (t + h)) < 1e-12);
    }
    int32_t ni = 0;
    int64_t disc = 0;
    bool stiff = false;
    VR nl = vr("n_elements_length"), dv = vr("discretization"), sv = vr("dynamic_stiffening");
    EXPECT(fmi3GetInt32(c, &nl, 1, &ni, 1), 0);
    CHECK(ni == 2);
    EXPECT(fmi3GetInt64(c, &dv, 1, &disc, 1), 0);
    EXPECT(fmi3GetBoolean(c, &sv, 1, &stiff, 1), 0);
    /* dependencies of a feedthrough output: the six inputs */
    size_t nd = 99;
    EXPECT(fmi3GetNumberOfVariableDependencies(c, vr("domega_2"), &nd), 0);
    if (nd <= 16) {
        size_t e[16], ei[16];
        VR ind[16];
        int kinds[16];
        EXPECT(fmi3GetVariableDependencies(c, vr("domega_2"), e, ind, ei, kinds, nd), 0);
    } else {
        failures++;
    }
    /* states: got, serialized, restored into a fresh instance; corrupt blobs refused */
    S s1 = NULL, s2 = NULL, leftover = NULL;
    EXPECT(fmi3GetFMUState(c, &s1), 0);
    size_t size = 0;
    EXPECT(fmi3SerializedFMUStateSize(c, s1, &size), 0);
    uint8_t *buf = malloc(size);
    EXPECT(fmi3SerializeFMUState(c, s1, buf, size), 0);
    I other = instantiate(token, false);
    EXPECT(fmi3SetFMUState(other, s1), 3); /* another instance's handle */
    EXPECT(fmi3Reset(other), 0);
    EXPECT(fmi3DeserializeFMUState(other, buf, size, &s2), 0);
    EXPECT(fmi3SetFMUState(other, s2), 0);
    double a[4] = {0}, b[4] = {0};
    EXPECT_OK_OR_WARN(step(other, t, h));
    EXPECT(fmi3GetFloat64(other, ov, 4, a, 4), 0);
    buf[size / 2] ^= 0x55;
    S bad = NULL;
    EXPECT(fmi3DeserializeFMUState(other, buf, size, &bad), 3);
    EXPECT(fmi3Reset(other), 0);
    EXPECT(fmi3DeserializeFMUState(other, buf, 7, &bad), 3);
    free(buf);
    fmi3FreeInstance(other); /* with s2 allocated */
    /* the refused derivatives (providesDirectionalDerivatives="false") leave Terminated: back by the state */
    VR du = vr("domega_2"), dk = vr("torque_2");
    double seed = 1.0, sens = 0.0;
    EXPECT(fmi3GetDirectionalDerivative(c, &du, 1, &dk, 1, &seed, 1, &sens, 1), 3);
    EXPECT(fmi3SetFMUState(c, s1), 0);
    /* a step too long for the internal steps: fmi3Discard, then back to the state */
    EXPECT(step(c, t, 1e8), 2);
    EXPECT(fmi3SetFMUState(c, s1), 0);
    EXPECT_OK_OR_WARN(step(c, t, h));
    EXPECT(fmi3GetFloat64(c, ov, 4, b, 4), 0);
    CHECK(memcmp(a, b, sizeof a) == 0); /* the fresh instance continued bit for bit */
    EXPECT(fmi3FreeFMUState(c, &s1), 0);
    EXPECT(fmi3GetFMUState(c, &leftover), 0); /* freed with the instance */
    EXPECT(fmi3Terminate(c), 0);
    EXPECT(fmi3Reset(c), 0);
    fmi3FreeInstance(c);
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: %s lib.so fmi3/modelDescription.xml [cycles]\n", argv[0]); return 2; }
    int cycles = argc > 3 ? atoi(argv[3]) : 3;
    FILE *f = fopen(argv[2], "rb");
    if (!f) { perror(argv[2]); return 2; }
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    xml = calloc(1, len + 1);
    if (fread(xml, 1, len, f) != (size_t)len) return 2;
    fclose(f);
    char *g = strstr(xml, " instantiationToken=\"");
    if (!g) return 2;
    g += strlen(" instantiationToken=\"");
    size_t gl = strcspn(g, "\"");
    memcpy(token, g, gl < sizeof token - 1 ? gl : sizeof token - 1);

    if (!open_library(argv[1])) return 2;
#define L(name) *(void **)&name = sym(#name);
    L(fmi3InstantiateCoSimulation) L(fmi3InstantiateModelExchange)
    L(fmi3InstantiateScheduledExecution) L(fmi3FreeInstance) L(fmi3SetDebugLogging)
    L(fmi3EnterInitializationMode) L(fmi3ExitInitializationMode) L(fmi3Terminate) L(fmi3Reset)
    L(fmi3GetFloat64) L(fmi3SetFloat64) L(fmi3GetInt32) L(fmi3SetInt32) L(fmi3GetInt64)
    L(fmi3GetUInt64) L(fmi3SetUInt64) L(fmi3EnterConfigurationMode) L(fmi3ExitConfigurationMode)
    L(fmi3SetInt64) L(fmi3GetBoolean) L(fmi3SetBoolean) L(fmi3GetFloat32) L(fmi3GetString)
    L(fmi3GetBinary) L(fmi3GetClock) L(fmi3GetNumberOfVariableDependencies)
    L(fmi3GetVariableDependencies) L(fmi3GetFMUState) L(fmi3SetFMUState) L(fmi3FreeFMUState)
    L(fmi3SerializedFMUStateSize) L(fmi3SerializeFMUState) L(fmi3DeserializeFMUState)
    L(fmi3GetDirectionalDerivative) L(fmi3GetAdjointDerivative) L(fmi3GetOutputDerivatives)
    L(fmi3DoStep) L(fmi3EnterEventMode) L(fmi3UpdateDiscreteStates) L(fmi3GetIntervalDecimal)
    if (strstr(xml, "modelName=\"FlexSpacecraft\"")) {
        for (int k = 0; k < cycles; k++) spacecraft_cycle(k);
    } else {
        for (int k = 0; k < cycles; k++) cycle(k);
    }
    close_library();
    free(xml);
    if (env_mismatch) { fprintf(stderr, "%d messages with another instanceEnvironment\n", env_mismatch); failures++; }
    printf("leakcheck3: %d cycles, %d messages logged (%d errors, all expected), %d failures\n",
           cycles, messages, errors_logged, failures);
    return failures ? 1 : 0;
}
