/* A small test FMU for fmi-import's tests and doc examples, and for orca-opt's FMI 3.0
 * import tests: a mass-spring-damper (m = 1) following a step input u,
 *     x'' = k (u - x) - c x'   (c only when `damped`),
 * integrated by classical RK4 with n_sub substeps per communication step. Outputs x, v, the
 * running peak of x and the integral of |x - u| (trapezoidal over the substeps). One library
 * exports both the FMI 2.0 and the FMI 3.0 Co-Simulation functions; modelDescription2.xml
 * and modelDescription3.xml describe the same variables. With terminate_at > 0 the model
 * ends itself there (FMI 2.0: Discard and fmi2Terminated; FMI 3.0: terminateSimulation). */
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))
#define TOKEN "{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}"
enum { VR_TIME, VR_K, VR_C, VR_X, VR_V, VR_PEAK, VR_IAE, VR_U, VR_NSUB, VR_DAMPED, VR_LABEL, VR_TERM, NVR };

typedef struct {
    double time, k, c, x, v, peak, iae, u, term;
    int n_sub;
    bool damped, terminated;
    char label[64];
    int version; /* 2 or 3 */
    void *env;
    void *logger;
} Osc;

static void reset_values(Osc *o) {
    o->time = 0; o->k = 4; o->c = 0.8; o->x = 0; o->v = 0; o->peak = 0; o->iae = 0; o->u = 1;
    o->term = 0; o->n_sub = 10; o->damped = true; o->terminated = false;
    strcpy(o->label, "osc");
}

typedef void (*Log2)(void *, const char *, int, const char *, const char *, ...);
typedef void (*Log3)(void *, int, const char *, const char *);

static void say(Osc *o, int status, const char *msg) {
    if (!o->logger) return;
    if (o->version == 2) ((Log2)o->logger)(o->env, "osc", status, "logAll", "%s", msg);
    else ((Log3)o->logger)(o->env, status, "logAll", msg);
}

static void accel(const Osc *o, double x, double v, double *a) {
    *a = o->k * (o->u - x) - (o->damped ? o->c * v : 0.0);
}

/* Advances from time t by h; returns 0, or 2 when the model ended itself inside the step. */
static int advance(Osc *o, double t, double h) {
    double end = t + h;
    if (o->term > 0 && end > o->term + 1e-12) { end = o->term; }
    int n = o->n_sub;
    double dt = (end - t) / n;
    for (int i = 0; i < n; i++) {
        double x = o->x, v = o->v, a1, a2, a3, a4;
        accel(o, x, v, &a1);
        accel(o, x + 0.5 * dt * v, v + 0.5 * dt * a1, &a2);
        accel(o, x + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2, &a3);
        accel(o, x + dt * (v + 0.5 * dt * a2), v + dt * a3, &a4);
        double e0 = fabs(o->x - o->u);
        o->x = x + dt * (v + dt / 6.0 * (a1 + a2 + a3));
        o->v = v + dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
        o->iae += 0.5 * dt * (e0 + fabs(o->x - o->u));
        if (o->x > o->peak) o->peak = o->x;
    }
    o->time = end;
    if (end < t + h - 1e-12) { o->terminated = true; say(o, 0, "terminate_at reached"); return 2; }
    return 0;
}

static double *real_ref(Osc *o, unsigned vr) {
    switch (vr) {
    case VR_TIME: return &o->time; case VR_K: return &o->k; case VR_C: return &o->c;
    case VR_X: return &o->x; case VR_V: return &o->v; case VR_PEAK: return &o->peak;
    case VR_IAE: return &o->iae; case VR_U: return &o->u; case VR_TERM: return &o->term;
    default: return NULL;
    }
}

static int get_reals(Osc *o, const unsigned *vr, size_t n, double *v) {
    for (size_t i = 0; i < n; i++) { double *p = real_ref(o, vr[i]); if (!p) return 3; v[i] = *p; }
    return 0;
}
static int set_reals(Osc *o, const unsigned *vr, size_t n, const double *v) {
    for (size_t i = 0; i < n; i++) {
        double *p = real_ref(o, vr[i]);
        if (!p || vr[i] == VR_TIME || vr[i] == VR_X || vr[i] == VR_V || vr[i] == VR_PEAK || vr[i] == VR_IAE) return 3;
        if (!isfinite(v[i]) || ((vr[i] == VR_K || vr[i] == VR_C) && v[i] < 0)) { say(o, 3, "value out of range"); return 3; }
        *p = v[i];
    }
    return 0;
}
static int set_label(Osc *o, const unsigned *vr, size_t n, const char *const *v) {
    for (size_t i = 0; i < n; i++) {
        if (vr[i] != VR_LABEL || !v[i] || strlen(v[i]) >= sizeof o->label) return 3;
        strcpy(o->label, v[i]);
        say(o, 0, o->label);
    }
    return 0;
}
static int get_label(Osc *o, const unsigned *vr, size_t n, const char **v) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_LABEL) return 3; v[i] = o->label; }
    return 0;
}

static Osc *create(int version, const char *token, void *env, void *logger) {
    Osc *o = calloc(1, sizeof *o);
    if (!o) return NULL;
    reset_values(o);
    o->version = version; o->env = env; o->logger = logger;
    if (!token || strcmp(token, TOKEN) != 0) { say(o, 3, "wrong GUID / instantiation token"); free(o); return NULL; }
    return o;
}

/* ---------------- FMI 2.0 ---------------- */
typedef struct { void *logger, *alloc, *free, *step; void *env; } Cb2;
EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT void *fmi2Instantiate(const char *name, int type, const char *guid, const char *res, const Cb2 *cb, int vis, int log) {
    if (type != 1 || !cb) return NULL;
    return create(2, guid, cb->env, cb->logger);
}
EXPORT void fmi2FreeInstance(void *c) { free(c); }
EXPORT int fmi2SetDebugLogging(void *c, int on, size_t n, const char *const *cat) { return 0; }
EXPORT int fmi2SetupExperiment(void *c, int td, double tol, double t0, int sd, double stop) { ((Osc *)c)->time = t0; return 0; }
EXPORT int fmi2EnterInitializationMode(void *c) { return 0; }
EXPORT int fmi2ExitInitializationMode(void *c) { return 0; }
EXPORT int fmi2Terminate(void *c) { return 0; }
EXPORT int fmi2Reset(void *c) { Osc *o = c; reset_values(o); return 0; }
EXPORT int fmi2GetReal(void *c, const unsigned *vr, size_t n, double *v) { return get_reals(c, vr, n, v); }
EXPORT int fmi2SetReal(void *c, const unsigned *vr, size_t n, const double *v) { return set_reals(c, vr, n, v); }
EXPORT int fmi2GetInteger(void *c, const unsigned *vr, size_t n, int *v) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_NSUB) return 3; v[i] = ((Osc *)c)->n_sub; } return 0;
}
EXPORT int fmi2SetInteger(void *c, const unsigned *vr, size_t n, const int *v) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_NSUB || v[i] < 1) return 3; ((Osc *)c)->n_sub = v[i]; } return 0;
}
EXPORT int fmi2GetBoolean(void *c, const unsigned *vr, size_t n, int *v) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_DAMPED) return 3; v[i] = ((Osc *)c)->damped; } return 0;
}
EXPORT int fmi2SetBoolean(void *c, const unsigned *vr, size_t n, const int *v) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_DAMPED) return 3; ((Osc *)c)->damped = v[i] != 0; } return 0;
}
EXPORT int fmi2GetString(void *c, const unsigned *vr, size_t n, const char **v) { return get_label(c, vr, n, v); }
EXPORT int fmi2SetString(void *c, const unsigned *vr, size_t n, const char *const *v) { return set_label(c, vr, n, v); }
EXPORT int fmi2DoStep(void *c, double t, double h, int no_set) {
    Osc *o = c;
    if (o->terminated) return 3;
    return advance(o, t, h);
}
EXPORT int fmi2GetRealStatus(void *c, int kind, double *v) { if (kind == 2) { *v = ((Osc *)c)->time; return 0; } return 3; }
EXPORT int fmi2GetBooleanStatus(void *c, int kind, int *v) { if (kind == 3) { *v = ((Osc *)c)->terminated; return 0; } return 3; }
#define STUB2(name, ...) EXPORT int name(__VA_ARGS__) { return 3; }
STUB2(fmi2GetFMUstate, void *c, void **s)
STUB2(fmi2SetFMUstate, void *c, void *s)
STUB2(fmi2FreeFMUstate, void *c, void **s)
STUB2(fmi2SerializedFMUstateSize, void *c, void *s, size_t *n)
STUB2(fmi2SerializeFMUstate, void *c, void *s, char *b, size_t n)
STUB2(fmi2DeSerializeFMUstate, void *c, const char *b, size_t n, void **s)
STUB2(fmi2GetDirectionalDerivative, void *c, const unsigned *a, size_t na, const unsigned *b, size_t nb, const double *dv, double *dz)
STUB2(fmi2SetRealInputDerivatives, void *c, const unsigned *vr, size_t n, const int *o, const double *v)
STUB2(fmi2GetRealOutputDerivatives, void *c, const unsigned *vr, size_t n, const int *o, double *v)
STUB2(fmi2CancelStep, void *c)
STUB2(fmi2GetStatus, void *c, int k, int *v)
STUB2(fmi2GetIntegerStatus, void *c, int k, int *v)
STUB2(fmi2GetStringStatus, void *c, int k, const char **v)

/* ---------------- FMI 3.0 ---------------- */
EXPORT const char *fmi3GetVersion(void) { return "3.0"; }
EXPORT void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *res, bool vis, bool log,
        bool event_mode, bool early, const unsigned *req, size_t nreq, void *env, void *logger, void *update) {
    return create(3, token, env, logger);
}
EXPORT void fmi3FreeInstance(void *c) { free(c); }
EXPORT int fmi3SetDebugLogging(void *c, bool on, size_t n, const char *const *cat) { return 0; }
EXPORT int fmi3EnterInitializationMode(void *c, bool td, double tol, double t0, bool sd, double stop) { ((Osc *)c)->time = t0; return 0; }
EXPORT int fmi3ExitInitializationMode(void *c) { return 0; }
EXPORT int fmi3Terminate(void *c) { return 0; }
EXPORT int fmi3Reset(void *c) { reset_values(c); return 0; }
EXPORT int fmi3EnterStepMode(void *c) { return 0; }
EXPORT int fmi3GetFloat64(void *c, const unsigned *vr, size_t n, double *v, size_t nv) { return nv == n ? get_reals(c, vr, n, v) : 3; }
EXPORT int fmi3SetFloat64(void *c, const unsigned *vr, size_t n, const double *v, size_t nv) { return nv == n ? set_reals(c, vr, n, v) : 3; }
EXPORT int fmi3GetInt32(void *c, const unsigned *vr, size_t n, int *v, size_t nv) { return fmi2GetInteger(c, vr, n, v); }
EXPORT int fmi3SetInt32(void *c, const unsigned *vr, size_t n, const int *v, size_t nv) { return fmi2SetInteger(c, vr, n, v); }
EXPORT int fmi3GetBoolean(void *c, const unsigned *vr, size_t n, bool *v, size_t nv) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_DAMPED) return 3; v[i] = ((Osc *)c)->damped; } return 0;
}
EXPORT int fmi3SetBoolean(void *c, const unsigned *vr, size_t n, const bool *v, size_t nv) {
    for (size_t i = 0; i < n; i++) { if (vr[i] != VR_DAMPED) return 3; ((Osc *)c)->damped = v[i]; } return 0;
}
EXPORT int fmi3GetString(void *c, const unsigned *vr, size_t n, const char **v, size_t nv) { return get_label(c, vr, n, v); }
EXPORT int fmi3SetString(void *c, const unsigned *vr, size_t n, const char *const *v, size_t nv) { return set_label(c, vr, n, v); }
EXPORT int fmi3DoStep(void *c, double t, double h, bool no_set, bool *event, bool *terminate, bool *early, double *last) {
    Osc *o = c;
    if (o->terminated) return 3;
    advance(o, t, h);
    *event = false; *early = false; *terminate = o->terminated; *last = o->time;
    return 0;
}
#define STUB3(name, ...) EXPORT int name(__VA_ARGS__) { return 3; }
STUB3(fmi3EnterEventMode, void *c)
STUB3(fmi3GetFloat32, void *c, const unsigned *vr, size_t n, float *v, size_t nv)
STUB3(fmi3GetInt8, void *c, const unsigned *vr, size_t n, signed char *v, size_t nv)
STUB3(fmi3GetUInt8, void *c, const unsigned *vr, size_t n, unsigned char *v, size_t nv)
STUB3(fmi3GetInt16, void *c, const unsigned *vr, size_t n, short *v, size_t nv)
STUB3(fmi3GetUInt16, void *c, const unsigned *vr, size_t n, unsigned short *v, size_t nv)
STUB3(fmi3GetUInt32, void *c, const unsigned *vr, size_t n, unsigned *v, size_t nv)
STUB3(fmi3GetInt64, void *c, const unsigned *vr, size_t n, long long *v, size_t nv)
STUB3(fmi3GetUInt64, void *c, const unsigned *vr, size_t n, unsigned long long *v, size_t nv)
STUB3(fmi3GetBinary, void *c, const unsigned *vr, size_t n, size_t *s, const unsigned char **v, size_t nv)
STUB3(fmi3SetFloat32, void *c, const unsigned *vr, size_t n, const float *v, size_t nv)
STUB3(fmi3SetInt8, void *c, const unsigned *vr, size_t n, const signed char *v, size_t nv)
STUB3(fmi3SetUInt8, void *c, const unsigned *vr, size_t n, const unsigned char *v, size_t nv)
STUB3(fmi3SetInt16, void *c, const unsigned *vr, size_t n, const short *v, size_t nv)
STUB3(fmi3SetUInt16, void *c, const unsigned *vr, size_t n, const unsigned short *v, size_t nv)
STUB3(fmi3SetUInt32, void *c, const unsigned *vr, size_t n, const unsigned *v, size_t nv)
STUB3(fmi3SetInt64, void *c, const unsigned *vr, size_t n, const long long *v, size_t nv)
STUB3(fmi3SetUInt64, void *c, const unsigned *vr, size_t n, const unsigned long long *v, size_t nv)
STUB3(fmi3SetBinary, void *c, const unsigned *vr, size_t n, const size_t *s, const unsigned char *const *v, size_t nv)
STUB3(fmi3GetNumberOfVariableDependencies, void *c, unsigned vr, size_t *n)
STUB3(fmi3GetVariableDependencies, void *c, unsigned vr, size_t *a, unsigned *b, size_t *d, int *k, size_t n)
STUB3(fmi3GetFMUState, void *c, void **s)
STUB3(fmi3SetFMUState, void *c, void *s)
STUB3(fmi3FreeFMUState, void *c, void **s)
STUB3(fmi3SerializedFMUStateSize, void *c, void *s, size_t *n)
STUB3(fmi3SerializeFMUState, void *c, void *s, unsigned char *b, size_t n)
STUB3(fmi3DeserializeFMUState, void *c, const unsigned char *b, size_t n, void **s)
STUB3(fmi3GetDirectionalDerivative, void *c, const unsigned *u, size_t nu, const unsigned *k, size_t nk, const double *s, size_t ns, double *d, size_t nd)
STUB3(fmi3GetAdjointDerivative, void *c, const unsigned *u, size_t nu, const unsigned *k, size_t nk, const double *s, size_t ns, double *d, size_t nd)
STUB3(fmi3EnterConfigurationMode, void *c)
STUB3(fmi3ExitConfigurationMode, void *c)
STUB3(fmi3EvaluateDiscreteStates, void *c)
STUB3(fmi3UpdateDiscreteStates, void *c, bool *a, bool *b, bool *d, bool *e, bool *f, double *g)
STUB3(fmi3GetOutputDerivatives, void *c, const unsigned *vr, size_t n, const int *o, double *v, size_t nv)
STUB3(fmi3GetClock, void *c, const unsigned *vr, size_t n, bool *v)
STUB3(fmi3SetClock, void *c, const unsigned *vr, size_t n, const bool *v)
STUB3(fmi3GetIntervalDecimal, void *c, const unsigned *vr, size_t n, double *v, int *q)
STUB3(fmi3GetIntervalFraction, void *c, const unsigned *vr, size_t n, unsigned long long *a, unsigned long long *b, int *q)
STUB3(fmi3GetShiftDecimal, void *c, const unsigned *vr, size_t n, double *v)
STUB3(fmi3GetShiftFraction, void *c, const unsigned *vr, size_t n, unsigned long long *a, unsigned long long *b)
STUB3(fmi3SetIntervalDecimal, void *c, const unsigned *vr, size_t n, const double *v)
STUB3(fmi3SetIntervalFraction, void *c, const unsigned *vr, size_t n, const unsigned long long *a, const unsigned long long *b)
STUB3(fmi3SetShiftDecimal, void *c, const unsigned *vr, size_t n, const double *v)
STUB3(fmi3SetShiftFraction, void *c, const unsigned *vr, size_t n, const unsigned long long *a, const unsigned long long *b)
STUB3(fmi3ActivateModelPartition, void *c, unsigned vr, double t)
/* Model Exchange and Scheduled Execution are not offered (the model description declares
 * neither); importers such as fmpy still resolve every FMI 3.0 function. */
EXPORT void *fmi3InstantiateModelExchange(const char *n, const char *t, const char *r, bool v, bool l, void *e, void *m) { return NULL; }
EXPORT void *fmi3InstantiateScheduledExecution(const char *n, const char *t, const char *r, bool v, bool l, void *e, void *m, void *a, void *b, void *d) { return NULL; }
STUB3(fmi3EnterContinuousTimeMode, void *c)
STUB3(fmi3CompletedIntegratorStep, void *c, bool no_set, bool *a, bool *b)
STUB3(fmi3SetTime, void *c, double t)
STUB3(fmi3SetContinuousStates, void *c, const double *x, size_t n)
STUB3(fmi3GetContinuousStateDerivatives, void *c, double *x, size_t n)
STUB3(fmi3GetEventIndicators, void *c, double *x, size_t n)
STUB3(fmi3GetContinuousStates, void *c, double *x, size_t n)
STUB3(fmi3GetNominalsOfContinuousStates, void *c, double *x, size_t n)
STUB3(fmi3GetNumberOfEventIndicators, void *c, size_t *n)
STUB3(fmi3GetNumberOfContinuousStates, void *c, size_t *n)
