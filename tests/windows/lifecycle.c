/* A lifecycle through the FMI 2.0 C ABI of BrakeContact, for Windows (LoadLibrary, built with
 * mingw-w64, run under Wine) and Linux (dlopen, built with the host's cc): the same source
 * prints the same lines on both, each value as the hex of its IEEE-754 bits, so that the test
 * can compare the two binaries bit for bit.
 *
 *   lifecycle <library> <guid> <name>=<value reference> ...
 *
 * The test passes the value references it read from the model description; nothing here
 * repeats the description. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t l, const char *name) { return (void *)GetProcAddress(l, name); }
static long load_error(void) { return (long)GetLastError(); }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t l, const char *name) { return dlsym(l, name); }
static long load_error(void) { return 0; }
#endif

typedef void *component_t;
typedef unsigned int vr_t;
typedef void (*logger_t)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    logger_t logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *environment;
} callbacks_t;

static int log_lines = 0;
static void logger(void *env, const char *name, int status, const char *category, const char *format, ...) {
    (void)env; (void)name; (void)category; (void)format;
    log_lines++;
    printf("log status %d\n", status);
}

#define API(ret, name, args) static ret (*name) args
API(component_t, fmi2Instantiate, (const char *, int, const char *, const char *, const callbacks_t *, int, int));
API(void, fmi2FreeInstance, (component_t));
API(int, fmi2SetupExperiment, (component_t, int, double, double, int, double));
API(int, fmi2EnterInitializationMode, (component_t));
API(int, fmi2ExitInitializationMode, (component_t));
API(int, fmi2Terminate, (component_t));
API(int, fmi2Reset, (component_t));
API(int, fmi2DoStep, (component_t, double, double, int));
API(int, fmi2GetReal, (component_t, const vr_t *, size_t, double *));
API(int, fmi2SetReal, (component_t, const vr_t *, size_t, const double *));
API(int, fmi2SetInteger, (component_t, const vr_t *, size_t, const int *));
API(int, fmi2GetFMUstate, (component_t, void **));
API(int, fmi2SetFMUstate, (component_t, void *));
API(int, fmi2FreeFMUstate, (component_t, void **));
API(int, fmi2SerializedFMUstateSize, (component_t, void *, size_t *));
API(int, fmi2SerializeFMUstate, (component_t, void *, char *, size_t));
API(int, fmi2DeSerializeFMUstate, (component_t, const char *, size_t, void **));

static int reference_count;
static char **references;

static vr_t vr(const char *name) {
    size_t n = strlen(name);
    for (int i = 0; i < reference_count; i++)
        if (strncmp(references[i], name, n) == 0 && references[i][n] == '=')
            return (vr_t)strtoul(references[i] + n + 1, NULL, 10);
    fprintf(stderr, "no value reference given for %s\n", name);
    exit(2);
}

static void expect(int status, int wanted, const char *what) {
    if (status != wanted) { printf("FAIL %s: status %d, wanted %d\n", what, status, wanted); exit(1); }
}

static void print_real(const char *label, double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf("%s %016llx\n", label, (unsigned long long)bits);
}

static const char *OUTPUTS[] = {"Fx", "mu", "slip", "omegaWheel", "omegaDot", "xC", "adhesionFraction", "frictionPower"};
#define N_OUTPUTS (sizeof OUTPUTS / sizeof OUTPUTS[0])

static void print_outputs(component_t c, const char *tag, int step) {
    vr_t refs[N_OUTPUTS];
    double values[N_OUTPUTS];
    char label[96];
    for (size_t i = 0; i < N_OUTPUTS; i++) refs[i] = vr(OUTPUTS[i]);
    expect(fmi2GetReal(c, refs, N_OUTPUTS, values), 0, "fmi2GetReal");
    for (size_t i = 0; i < N_OUTPUTS; i++) {
        snprintf(label, sizeof label, "%s %d %s", tag, step, OUTPUTS[i]);
        print_real(label, values[i]);
    }
}

/* The inputs of braking step k: a brake ramp, load transfer and, for a prescribed wheel
 * (mode 1), a varying spin; an integrated wheel (mode 2) turns by itself. */
static void braking_inputs(component_t c, int k, int mode) {
    double t = k * 1e-3;
    vr_t refs[4] = {vr("Fz"), vr("V"), vr("Tb"), vr("omega")};
    double values[4] = {3000.0 + 600.0 * t, 30.0 - 5.0 * t, 400.0 * t, (30.0 - 5.0 * t) / 0.2596 * (0.95 - 0.1 * t)};
    expect(fmi2SetReal(c, refs, mode == 1 ? 4 : 3, values), 0, "fmi2SetReal inputs");
}

static component_t start(const char *guid, const char *name, int wheel_mode, const callbacks_t *cb) {
    component_t c = fmi2Instantiate(name, 1, guid, "", cb, 0, 0);
    if (!c) { printf("FAIL fmi2Instantiate\n"); exit(1); }
    expect(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0, "fmi2SetupExperiment");
    vr_t mode = vr("wheel.mode");
    expect(fmi2SetInteger(c, &mode, 1, &wheel_mode), 0, "fmi2SetInteger wheel.mode");
    expect(fmi2EnterInitializationMode(c), 0, "fmi2EnterInitializationMode");
    expect(fmi2ExitInitializationMode(c), 0, "fmi2ExitInitializationMode");
    return c;
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: lifecycle <library> <guid> <name>=<vr> ...\n"); return 2; }
    reference_count = argc - 3;
    references = argv + 3;
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    library_t lib = open_library(argv[1]);
    if (!lib) { printf("FAIL load %s: error %ld\n", argv[1], load_error()); return 1; }
#define LOAD(name) do { *(void **)&name = symbol(lib, #name); if (!name) { printf("FAIL symbol %s\n", #name); return 1; } } while (0)
    LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance); LOAD(fmi2SetupExperiment);
    LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode); LOAD(fmi2Terminate); LOAD(fmi2Reset);
    LOAD(fmi2DoStep); LOAD(fmi2GetReal); LOAD(fmi2SetReal); LOAD(fmi2SetInteger);
    LOAD(fmi2GetFMUstate); LOAD(fmi2SetFMUstate); LOAD(fmi2FreeFMUstate);
    LOAD(fmi2SerializedFMUstateSize); LOAD(fmi2SerializeFMUstate); LOAD(fmi2DeSerializeFMUstate);
    callbacks_t cb = {logger, NULL, NULL, NULL, NULL};
    const char *guid = argv[2];

    /* 1000 braking steps in each wheel mode (1 = prescribed, 2 = integrated). */
    for (int mode = 1; mode <= 2; mode++) {
        component_t c = start(guid, mode == 1 ? "prescribed" : "integrated", mode, &cb);
        char tag[32];
        snprintf(tag, sizeof tag, "mode%d", mode);
        for (int k = 0; k < 1000; k++) {
            braking_inputs(c, k, mode);
            expect(fmi2DoStep(c, k * 1e-3, 1e-3, 1), 0, "fmi2DoStep");
            if (k % 50 == 49) print_outputs(c, tag, k);
        }
        expect(fmi2Terminate(c), 0, "fmi2Terminate");
        fmi2FreeInstance(c);
    }

    /* FMU states: get, step on, set back and step again; serialize, deserialize, set. */
    component_t c = start(guid, "states", 2, &cb);
    for (int k = 0; k < 100; k++) { braking_inputs(c, k, 2); expect(fmi2DoStep(c, k * 1e-3, 1e-3, 1), 0, "step"); }
    void *state = NULL;
    expect(fmi2GetFMUstate(c, &state), 0, "fmi2GetFMUstate");
    size_t size = 0;
    expect(fmi2SerializedFMUstateSize(c, state, &size), 0, "fmi2SerializedFMUstateSize");
    printf("serialized size %zu\n", size);
    char *buffer = malloc(size);
    expect(fmi2SerializeFMUstate(c, state, buffer, size), 0, "fmi2SerializeFMUstate");
    for (int pass = 0; pass < 3; pass++) {
        if (pass == 1) expect(fmi2SetFMUstate(c, state), 0, "fmi2SetFMUstate");
        if (pass == 2) {
            void *restored = NULL;
            expect(fmi2DeSerializeFMUstate(c, buffer, size, &restored), 0, "fmi2DeSerializeFMUstate");
            expect(fmi2SetFMUstate(c, restored), 0, "fmi2SetFMUstate (deserialized)");
            expect(fmi2FreeFMUstate(c, &restored), 0, "fmi2FreeFMUstate");
        }
        for (int k = 100; k < 120; k++) { braking_inputs(c, k, 2); expect(fmi2DoStep(c, k * 1e-3, 1e-3, 1), 0, "step"); }
        print_outputs(c, pass == 0 ? "run" : pass == 1 ? "restored" : "deserialized", 119);
    }
    /* A truncated buffer is refused. */
    void *broken = NULL;
    printf("truncated status %d\n", fmi2DeSerializeFMUstate(c, buffer, size / 2, &broken));
    /* That fmi2Error left the error state: the state taken before brings the instance back. */
    expect(fmi2SetFMUstate(c, state), 0, "fmi2SetFMUstate (after the refused buffer)");
    free(buffer);
    expect(fmi2FreeFMUstate(c, &state), 0, "fmi2FreeFMUstate");

    /* Bad values are refused (fmi2Discard) and change nothing. */
    vr_t fz = vr("Fz");
    double before = 0.0, after = 0.0, nan = strtod("nan", NULL), huge = 1e300;
    expect(fmi2GetReal(c, &fz, 1, &before), 0, "get Fz");
    printf("nan status %d\n", fmi2SetReal(c, &fz, 1, &nan));
    printf("huge status %d\n", fmi2SetReal(c, &fz, 1, &huge));
    expect(fmi2GetReal(c, &fz, 1, &after), 0, "get Fz");
    print_real("Fz before", before);
    print_real("Fz after", after);
    vr_t mode = vr("wheel.mode");
    int three = 3;
    /* wheel.mode is fixed after initialization: fmi2Error, the error state, which Reset leaves. */
    printf("selector 3 status %d\n", fmi2SetInteger(c, &mode, 1, &three));
    expect(fmi2Reset(c), 0, "fmi2Reset");
    fmi2FreeInstance(c);
    printf("log lines %d\n", log_lines);
    printf("done\n");
    return 0;
}
