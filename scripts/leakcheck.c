/* Lifecycle driver for valgrind, and the C API harness of the Windows test: loads the library
 * with dlopen (LoadLibrary on Windows: library.h, so one file builds for both), as an
 * importer does, and runs instantiate / setup / initialize / step / get-set-free state /
 * serialize / deserialize / reset / free cycles, error paths included: wrong GUID, bad
 * parameter, NaN input, wrong call order (each fmi2Error left by fmi2Reset or
 * fmi2SetFMUstate), NULL arguments, a discarded step, a corrupt blob and a state of other
 * parameters set into another instance, a blown-up traditional model at 20 rad/s about a2,
 * freeing with states still allocated. Then the paper's spin-up (Omega = 20 rad/s in 5 s, 8x4,
 * 10 ms steps), present and traditional, with a state moved to a second instance and a reset;
 * it prints "value NAME X" lines (%.17g) that scripts/windows_test.sh compares between the
 * Linux and the Windows build. Value references and the GUID are read from modelDescription.xml.
 *   leakcheck <path/to/libflexplate.so|FlexPlate.dll> <path/to/modelDescription.xml> [cycles]
 * With FlexSpacecraft's description (modelDescription/flexspacecraft/fmi2/) the cycles are
 * FlexSpacecraft's instead (spacecraft_cycle): bad parameters, torque steps, states into another
 * instance, a corrupt blob, a discarded step, reset, freeing with states allocated.
 * Exit 0 when every call returned what it should. */
#include "library.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *C;
typedef void *S;
typedef int St;
typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *alloc, *free_, *step_finished, *env;
} Callbacks;

static int messages, errors_logged;
static void logger(void *env, const char *name, int status, const char *cat, const char *fmt, ...) {
    char buf[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    (void)env; (void)name; (void)cat;
    messages++;
    if (status >= 3) errors_logged++;
    if (getenv("LEAKCHECK_VERBOSE")) fprintf(stderr, "[%d] %s\n", status, buf);
}

#define F(ret, name, ...) static ret (*name)(__VA_ARGS__);
F(C, fmi2Instantiate, const char *, int, const char *, const char *, const Callbacks *, int, int)
F(void, fmi2FreeInstance, C)
F(St, fmi2SetupExperiment, C, int, double, double, int, double)
F(St, fmi2EnterInitializationMode, C)
F(St, fmi2ExitInitializationMode, C)
F(St, fmi2Terminate, C)
F(St, fmi2Reset, C)
F(St, fmi2SetReal, C, const unsigned *, size_t, const double *)
F(St, fmi2GetReal, C, const unsigned *, size_t, double *)
F(St, fmi2SetInteger, C, const unsigned *, size_t, const int *)
F(St, fmi2SetBoolean, C, const unsigned *, size_t, const int *)
F(St, fmi2DoStep, C, double, double, int)
F(St, fmi2GetFMUstate, C, S *)
F(St, fmi2SetFMUstate, C, S)
F(St, fmi2FreeFMUstate, C, S *)
F(St, fmi2SerializedFMUstateSize, C, S, size_t *)
F(St, fmi2SerializeFMUstate, C, S, char *, size_t)
F(St, fmi2DeSerializeFMUstate, C, const char *, size_t, S *)

static char *xml;
static char guid[128];
static unsigned vr(const char *name) {
    char pat[128];
    snprintf(pat, sizeof pat, "name=\"%s\" valueReference=\"", name);
    char *p = strstr(xml, pat);
    if (!p) { fprintf(stderr, "no variable %s\n", name); exit(2); }
    return (unsigned)atoi(p + strlen(pat));
}

static int failures;
#define EXPECT(call, want) do { St s_ = (call); if (s_ != (want)) { \
    fprintf(stderr, "line %d: %s returned %d, expected %d\n", __LINE__, #call, s_, want); failures++; } } while (0)
#define EXPECT_OK_OR_WARN(call) do { St s_ = (call); if (s_ > 1) { \
    fprintf(stderr, "line %d: %s returned %d\n", __LINE__, #call, s_); failures++; } } while (0)

static Callbacks cb = {logger, NULL, NULL, NULL, NULL};

static C instantiate(const char *g) {
    return fmi2Instantiate("leakcheck", 1, g, "file:///tmp", &cb, 0, 1);
}

static void small(C c) {
    unsigned v[2] = {vr("n_elements_length"), vr("n_elements_width")};
    int n[2] = {4, 2};
    EXPECT(fmi2SetInteger(c, v, 2, n), 0);
}

static void set(C c, const char *name, double x, St want) {
    unsigned v = vr(name);
    EXPECT(fmi2SetReal(c, &v, 1, &x), want);
}

static void cycle(int k) {
    /* wrong GUID: NULL, nothing allocated */
    if (instantiate("{00000000-0000-0000-0000-000000000000}") != NULL) failures++;

    C c = instantiate(guid);
    if (!c) { failures++; return; }
    /* wrong call order: fmi2Error and the error state, left by fmi2Reset */
    EXPECT(fmi2DoStep(c, 0, 0.01, 1), 3);
    EXPECT(fmi2ExitInitializationMode(c), 3);
    /* NULL arguments */
    EXPECT(fmi2GetReal(c, NULL, 2, NULL), 3);
    EXPECT(fmi2GetFMUstate(c, NULL), 3);
    EXPECT(fmi2FreeFMUstate(c, NULL), 0);
    EXPECT(fmi2DoStep(NULL, 0, 0.01, 1), 3);
    EXPECT(fmi2Reset(c), 0);
    /* bad parameter: refused at fmi2ExitInitializationMode, then fixed */
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 1, 100.0), 0);
    small(c);
    set(c, "thickness", -1.0, 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 3);
    set(c, "thickness", NAN, 3);
    EXPECT(fmi2Reset(c), 0);
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 0, 0), 0);
    small(c);
    set(c, "omega_2", 2.0 + k, 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    /* NaN input refused (error state), stepping goes on from a state saved before */
    S s0 = NULL;
    EXPECT(fmi2GetFMUstate(c, &s0), 0);
    set(c, "omega_1", NAN, 3);
    set(c, "omega_1", INFINITY, 3);
    EXPECT(fmi2SetFMUstate(c, s0), 0);
    double t = 0, h = 0.01;
    for (int i = 0; i < 20; i++, t += h) EXPECT_OK_OR_WARN(fmi2DoStep(c, t, h, 1));
    EXPECT(fmi2GetFMUstate(c, &s0), 0);
    EXPECT(fmi2DoStep(c, t, 0.0, 1), 3);
    EXPECT(fmi2DoStep(c, t, -1.0, 1), 3);
    EXPECT(fmi2DoStep(c, t + 5.0, h, 1), 3);
    EXPECT(fmi2SetFMUstate(c, s0), 0);
    /* a step too long for the internal steps: fmi2Discard, StepFailed */
    EXPECT(fmi2DoStep(c, t, 1e8, 1), 2);
    EXPECT(fmi2SetFMUstate(c, s0), 0);
    EXPECT(fmi2FreeFMUstate(c, &s0), 0);
    /* states: get, overwrite, set, serialize, deserialize (good, corrupt, truncated) */
    S s1 = NULL, s2 = NULL, s3 = NULL, leftover = NULL;
    EXPECT(fmi2GetFMUstate(c, &s1), 0);
    EXPECT_OK_OR_WARN(fmi2DoStep(c, t, h, 1)); t += h;
    EXPECT(fmi2GetFMUstate(c, &s1), 0); /* overwrite in place */
    EXPECT(fmi2GetFMUstate(c, &s2), 0);
    size_t size = 0;
    EXPECT(fmi2SerializedFMUstateSize(c, s1, &size), 0);
    char *buf = malloc(size);
    EXPECT(fmi2SerializeFMUstate(c, s1, buf, size), 0);
    EXPECT(fmi2SerializeFMUstate(c, s1, buf, size - 1), 3);
    EXPECT(fmi2DeSerializeFMUstate(c, buf, size, &s3), 0);
    EXPECT(fmi2SetFMUstate(c, s3), 0);
    buf[size / 2] ^= 0x55;
    S bad = NULL;
    EXPECT(fmi2DeSerializeFMUstate(c, buf, size, &bad), 3);
    EXPECT(fmi2DeSerializeFMUstate(c, buf, 7, &bad), 3);
    free(buf);
    EXPECT(fmi2SetFMUstate(c, s2), 0);
    EXPECT(fmi2FreeFMUstate(c, &s2), 0);
    EXPECT(fmi2SetFMUstate(c, s2), 3); /* freed: refused, not dereferenced */
    EXPECT(fmi2FreeFMUstate(c, &s1), 0);
    EXPECT(fmi2GetFMUstate(c, &leftover), 0); /* freed with the instance */
    (void)s3;
    /* another instance, with other parameters: the handle is refused, the serialized state
     * accepted (the plate is rebuilt from the state's parameters) */
    C other = instantiate(guid);
    EXPECT(fmi2SetupExperiment(other, 0, 0, 0, 0, 0), 0);
    unsigned v[2] = {vr("n_elements_length"), vr("n_elements_width")};
    int n[2] = {6, 2};
    EXPECT(fmi2SetInteger(other, v, 2, n), 0);
    EXPECT(fmi2EnterInitializationMode(other), 0);
    EXPECT(fmi2ExitInitializationMode(other), 0);
    EXPECT(fmi2SetFMUstate(other, leftover), 3);
    EXPECT(fmi2SerializedFMUstateSize(c, leftover, &size), 0);
    buf = malloc(size);
    EXPECT(fmi2SerializeFMUstate(c, leftover, buf, size), 0);
    S foreign = NULL;
    EXPECT(fmi2DeSerializeFMUstate(other, buf, size, &foreign), 0);
    EXPECT(fmi2SetFMUstate(other, foreign), 0);
    EXPECT_OK_OR_WARN(fmi2DoStep(other, t, h, 1));
    buf[size / 2] ^= 0x55;
    EXPECT(fmi2DeSerializeFMUstate(other, buf, size, &foreign), 3);
    free(buf);
    fmi2FreeInstance(other);
    EXPECT(fmi2SetFMUstate(c, leftover), 0);
    EXPECT(fmi2Terminate(c), 0);
    EXPECT(fmi2DoStep(c, t, h, 1), 3);
    EXPECT(fmi2Reset(c), 0);

    /* blown-up traditional model at 20 rad/s about a2 */
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 0, 0), 0);
    small(c);
    unsigned ds = vr("dynamic_stiffening");
    int no = 0;
    EXPECT(fmi2SetBoolean(c, &ds, 1, &no), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    int failed = 0;
    t = 0;
    for (int i = 0; i < 2000 && !failed; i++, t += h) {
        double w = fmin(20.0, 20.0 * t / 2.0);
        set(c, "omega_2", w, 0);
        St s = fmi2DoStep(c, t, h, 1);
        if (s == 3) failed = 1; else if (s > 1) failures++;
    }
    if (!failed) { fprintf(stderr, "traditional model did not blow up\n"); failures++; }
    S kept = NULL;
    EXPECT(fmi2GetFMUstate(c, &kept), 0);
    double tip = NAN;
    unsigned tv = vr("tip_u3");
    EXPECT(fmi2GetReal(c, &tv, 1, &tip), 0);
    if (!isfinite(tip)) failures++;
    EXPECT(fmi2DoStep(c, t, h, 1), 3);
    EXPECT(fmi2SetFMUstate(c, kept), 0);
    EXPECT(fmi2Terminate(c), 0);
    fmi2FreeInstance(c); /* with `kept` still allocated */
}

/* The paper's hub motion: omega_2 rises to W = 20 rad/s over T = 5 s with a smooth
 * acceleration W/T (1 - cos 2 pi t/T), then holds. Returns omega_2, writes domega_2. */
static double hub(double t, double *domega) {
    const double T = 5.0, W = 20.0, pi = 3.14159265358979323846;
    if (t >= T) { *domega = 0.0; return W; }
    double s = 2.0 * pi * t / T;
    *domega = W / T * (1.0 - cos(s));
    return W / T * (t - T / (2.0 * pi) * sin(s));
}

#define N_OUT 5
static const char *out_names[N_OUT] = {"tip_u3", "tip_u3_corner_pos", "root_force_1",
                                       "root_moment_2", "strain_energy"};

/* Initializes c on the default (paper) mesh, present or traditional. */
static void start(C c, int traditional) {
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 1, 10.0), 0);
    unsigned ds = vr("dynamic_stiffening");
    int flag = !traditional;
    EXPECT(fmi2SetBoolean(c, &ds, 1, &flag), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
}

/* One communication step of the spin-up from step i; returns its status, outputs into y. */
static St spin_step(C c, int i, const unsigned *out, double *y) {
    double h = 0.01, t = i * h, dw, w = hub(t, &dw);
    set(c, "omega_2", w, 0);
    set(c, "domega_2", dw, 0);
    St s = fmi2DoStep(c, t, h, 1);
    if (s <= 1) EXPECT(fmi2GetReal(c, out, N_OUT, y), 0);
    return s;
}

/* The spin-up for 10 s. Present: outputs every 0.5 s and the peak tip_u3 printed; at 5 s the
 * serialized state goes into a second instance, which must then step bit for bit alike; after
 * the run fmi2Reset and the first second again, bit for bit. Traditional: it must end in
 * fmi2Error (the divergence), whose time is printed. */
static void spinup(int traditional) {
    unsigned out[N_OUT];
    for (int k = 0; k < N_OUT; k++) out[k] = vr(out_names[k]);
    C c = instantiate(guid), twin = NULL;
    if (!c) { failures++; return; }
    start(c, traditional);
    double y[N_OUT], z[N_OUT], first[N_OUT], peak = 0.0;
    int steps = 1000, diverged = 0;
    for (int i = 0; i < steps; i++) {
        St s = spin_step(c, i, out, y);
        if (s == 3 && traditional) {
            printf("value traditional_error_time %.17g\n", (i + 1) * 0.01);
            diverged = 1;
            break;
        }
        if (s > 1) { fprintf(stderr, "spin-up step %d returned %d\n", i, s); failures++; break; }
        if (traditional) continue;
        if (y[0] > peak) peak = y[0];
        if (i == 99) memcpy(first, y, sizeof y);
        if ((i + 1) % 50 == 0)
            for (int k = 0; k < N_OUT; k++) printf("value %s@%.1f %.17g\n", out_names[k], (i + 1) * 0.01, y[k]);
        if (twin) {
            if (spin_step(twin, i, out, z) > 1 || memcmp(y, z, sizeof y)) {
                fprintf(stderr, "second instance differs at step %d\n", i);
                failures++;
            }
        }
        if (i == 499) { /* state of c -> serialized -> deserialized into a fresh instance */
            S st = NULL, copy = NULL;
            size_t size = 0;
            EXPECT(fmi2GetFMUstate(c, &st), 0);
            EXPECT(fmi2SerializedFMUstateSize(c, st, &size), 0);
            char *blob = malloc(size);
            EXPECT(fmi2SerializeFMUstate(c, st, blob, size), 0);
            twin = instantiate(guid);
            start(twin, 0);
            EXPECT(fmi2DeSerializeFMUstate(twin, blob, size, &copy), 0);
            EXPECT(fmi2SetFMUstate(twin, copy), 0);
            EXPECT(fmi2FreeFMUstate(twin, &copy), 0);
            EXPECT(fmi2FreeFMUstate(c, &st), 0);
            free(blob);
        }
    }
    if (traditional) {
        if (!diverged) { fprintf(stderr, "traditional spin-up did not end in fmi2Error\n"); failures++; }
    } else {
        printf("value peak_tip_u3 %.17g\n", peak);
        if (!(peak > 0.0521 && peak < 0.0523)) { fprintf(stderr, "peak tip_u3 %g, not ~0.0522\n", peak); failures++; }
        EXPECT(fmi2Reset(c), 0);
        start(c, 0);
        for (int i = 0; i < 100; i++) EXPECT_OK_OR_WARN(spin_step(c, i, out, y));
        if (memcmp(y, first, sizeof y)) { fprintf(stderr, "run after fmi2Reset differs\n"); failures++; }
        EXPECT(fmi2Terminate(c), 0);
    }
    if (twin) fmi2FreeInstance(twin);
    fmi2FreeInstance(c);
}

/* FlexSpacecraft: the same library, its own GUID and variables. */
static void spacecraft_cycle(int k) {
    if (instantiate("{00000000-0000-0000-0000-000000000000}") != NULL) failures++;
    C c = instantiate(guid);
    if (!c) { failures++; return; }
    /* bad parameters: a hub inertia that is not positive definite, n_plates out of range */
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 0, 0), 0);
    small(c);
    set(c, "hub_inertia_12", 6.0, 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 3);
    EXPECT(fmi2Reset(c), 0);
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 0, 0), 0);
    small(c);
    unsigned np = vr("n_plates");
    int five = 5;
    EXPECT(fmi2SetInteger(c, &np, 1, &five), 0);
    set(c, "torque_1", NAN, 3);
    EXPECT(fmi2Reset(c), 0);
    /* torque steps from a start spin */
    EXPECT(fmi2SetupExperiment(c, 0, 0, 0, 0, 0), 0);
    small(c);
    set(c, "omega_start_3", 0.1 * k, 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    double t = 0, h = 0.01, out[3];
    unsigned ov[3] = {vr("omega_2"), vr("domega_2"), vr("total_energy")};
    for (int i = 0; i < 10; i++, t += h) {
        set(c, "torque_2", i < 5 ? 1.0 : -1.0, 0);
        EXPECT_OK_OR_WARN(fmi2DoStep(c, t, h, 1));
        EXPECT(fmi2GetReal(c, ov, 3, out), 0);
    }
    /* states: got, serialized, restored into another instance; corrupt blobs refused */
    S s1 = NULL, s2 = NULL, leftover = NULL;
    EXPECT(fmi2GetFMUstate(c, &s1), 0);
    size_t size = 0;
    EXPECT(fmi2SerializedFMUstateSize(c, s1, &size), 0);
    char *buf = malloc(size);
    EXPECT(fmi2SerializeFMUstate(c, s1, buf, size), 0);
    C other = instantiate(guid);
    EXPECT(fmi2SetFMUstate(other, s1), 3); /* another instance's handle */
    EXPECT(fmi2Reset(other), 0);
    EXPECT(fmi2DeSerializeFMUstate(other, buf, size, &s2), 0);
    EXPECT(fmi2SetFMUstate(other, s2), 0);
    EXPECT_OK_OR_WARN(fmi2DoStep(other, t, h, 1));
    buf[size / 2] ^= 0x55;
    S bad = NULL;
    EXPECT(fmi2DeSerializeFMUstate(other, buf, size, &bad), 3);
    EXPECT(fmi2DeSerializeFMUstate(other, buf, 7, &bad), 3);
    free(buf);
    fmi2FreeInstance(other); /* with s2 allocated */
    /* a step too long for the internal steps: fmi2Discard, then back to the state */
    EXPECT(fmi2DoStep(c, t, 1e8, 1), 2);
    EXPECT(fmi2SetFMUstate(c, s1), 0);
    EXPECT(fmi2FreeFMUstate(c, &s1), 0);
    EXPECT_OK_OR_WARN(fmi2DoStep(c, t, h, 1));
    EXPECT(fmi2GetFMUstate(c, &leftover), 0); /* freed with the instance */
    EXPECT(fmi2Terminate(c), 0);
    EXPECT(fmi2Reset(c), 0);
    fmi2FreeInstance(c);
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: %s lib.so modelDescription.xml [cycles]\n", argv[0]); return 2; }
    int cycles = argc > 3 ? atoi(argv[3]) : 3;
    FILE *f = fopen(argv[2], "rb");
    if (!f) { perror(argv[2]); return 2; }
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    xml = calloc(1, len + 1);
    if (fread(xml, 1, len, f) != (size_t)len) return 2;
    fclose(f);
    char *g = strstr(xml, " guid=\"");
    if (!g) return 2;
    g += 7;
    size_t gl = strcspn(g, "\"");
    memcpy(guid, g, gl < sizeof guid - 1 ? gl : sizeof guid - 1);

    if (!open_library(argv[1])) return 2;
#define L(name) *(void **)&name = sym(#name);
    L(fmi2Instantiate) L(fmi2FreeInstance) L(fmi2SetupExperiment) L(fmi2EnterInitializationMode)
    L(fmi2ExitInitializationMode) L(fmi2Terminate) L(fmi2Reset) L(fmi2SetReal) L(fmi2GetReal)
    L(fmi2SetInteger) L(fmi2SetBoolean) L(fmi2DoStep) L(fmi2GetFMUstate) L(fmi2SetFMUstate)
    L(fmi2FreeFMUstate) L(fmi2SerializedFMUstateSize) L(fmi2SerializeFMUstate)
    L(fmi2DeSerializeFMUstate)
    if (strstr(xml, "modelName=\"FlexSpacecraft\"")) {
        for (int k = 0; k < cycles; k++) spacecraft_cycle(k);
    } else {
        for (int k = 0; k < cycles; k++) cycle(k);
        spinup(1);
        spinup(0);
    }
    close_library();
    free(xml);
    printf("leakcheck: %d cycles, %d messages logged (%d errors, all expected), %d failures\n",
           cycles, messages, errors_logged, failures);
    return failures ? 1 : 0;
}
