/* SPDX-License-Identifier: MIT OR Apache-2.0
 * sik_conformance FILE: runs the conformance vectors (conformance/README.md)
 * against the shoulder-ik library it is linked with. For every case: the
 * call's status must equal the expected one, the outputs must lie within the
 * case's tolerance (quaternions sign-agnostically, as rotation angles), and a
 * failing call must leave its output untouched. Prints the counts, the worst
 * error per call and the first failures in full; exits 0 only when every
 * case conforms. C99, no dependency but the library and libm. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shoulder_ik.h"

#define MAX_FIELDS 128
#define MAX_LINE 8192
#define MAX_SHOWN 10

enum { CALL_EVALUATE, CALL_ARM, CALL_DIRECTION, CALL_JOINT_ANGLES, CALL_AXES_QUAT, CALL_AXES_VEC3, CALL_RIG, CALL_COUNT };
static const char *const call_names[CALL_COUNT] = {
    "evaluate", "evaluate_arm", "evaluate_direction", "joint_angles", "axes_convert_quat", "axes_convert_vec3", "rig_evaluate",
};

typedef struct Case {
    int call;
    unsigned interpolation, side, out_of_range;
    int inputs;
    float in[MAX_FIELDS];
    int status;
    int outputs;
    double out[MAX_FIELDS];
    double tolerance;
} Case;

/* Radians between two rotations given as (x, y, z, w); q and -q alike. */
static double rotation_angle(const double *a, const float *b) {
    double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
    double nb = sqrt((double)b[0] * b[0] + (double)b[1] * b[1] + (double)b[2] * b[2] + (double)b[3] * b[3]);
    double ax = a[0] / na, ay = a[1] / na, az = a[2] / na, aw = a[3] / na;
    double bx = b[0] / nb, by = b[1] / nb, bz = b[2] / nb, bw = b[3] / nb;
    /* conj(a) * b */
    double x = aw * bx - ax * bw - ay * bz + az * by;
    double y = aw * by + ax * bz - ay * bw - az * bx;
    double z = aw * bz - ax * by + ay * bx - az * bw;
    double w = aw * bw + ax * bx + ay * by + az * bz;
    if (!(na > 0.0) || !(nb > 0.0) || nb != nb) return INFINITY;
    return 2.0 * atan2(sqrt(x * x + y * y + z * z), fabs(w));
}

/* Degrees between two angles, wrapped into [0, 180]. */
static double angle_difference(double expected, float got) {
    double d = fmod(fabs((double)got - expected), 360.0);
    if (d != d) return INFINITY;
    return d > 180.0 ? 360.0 - d : d;
}

static int parse_case(char *line, Case *c) {
    char *fields[2 * MAX_FIELDS + 16];
    int count = 0;
    for (char *field = strtok(line, ",\r\n"); field != NULL && count < (int)(sizeof fields / sizeof *fields);
         field = strtok(NULL, ",\r\n")) {
        fields[count++] = field;
    }
    if (count < 8) return 0;
    c->call = -1;
    for (int k = 0; k < CALL_COUNT; ++k) {
        if (strcmp(fields[0], call_names[k]) == 0) c->call = k;
    }
    if (c->call < 0) return 0;
    c->interpolation = (unsigned)strtoul(fields[1], NULL, 10);
    c->side = (unsigned)strtoul(fields[2], NULL, 10);
    c->out_of_range = (unsigned)strtoul(fields[3], NULL, 10);
    c->inputs = atoi(fields[4]);
    if (c->inputs < 0 || c->inputs > MAX_FIELDS || count < 8 + c->inputs) return 0;
    for (int k = 0; k < c->inputs; ++k) c->in[k] = strtof(fields[5 + k], NULL);
    c->status = atoi(fields[5 + c->inputs]);
    c->outputs = atoi(fields[6 + c->inputs]);
    if (c->outputs < 0 || c->outputs > MAX_FIELDS || count != 8 + c->inputs + c->outputs) return 0;
    for (int k = 0; k < c->outputs; ++k) c->out[k] = strtod(fields[7 + c->inputs + k], NULL);
    c->tolerance = strtod(fields[7 + c->inputs + c->outputs], NULL);
    return c->tolerance > 0.0;
}

static SikQuat quat_at(const float *v) {
    SikQuat q = {v[0], v[1], v[2], v[3]};
    return q;
}

static SikVec3 vec_at(const float *v) {
    SikVec3 r = {v[0], v[1], v[2]};
    return r;
}

static SikBone bone_at(const float *v) {
    SikBone b;
    b.rotation = quat_at(v);
    b.position = vec_at(v + 4);
    return b;
}

/* Runs one case: the status, the outputs (as floats) and whether a failing
 * call left its output untouched. */
static SikStatus run_case(const Case *c, const SikSolver *solver, float *got, int *untouched) {
    enum { SENTINEL_BYTE = 0x5a };
    unsigned char sentinel[sizeof(SikRigOutput) > sizeof(SikShoulderPose) ? sizeof(SikRigOutput) : sizeof(SikShoulderPose)];
    memset(sentinel, SENTINEL_BYTE, sizeof sentinel);
    SikStatus status = SIK_ERROR_INVALID_ARGUMENT;
    *untouched = 1;
    switch (c->call) {
    case CALL_EVALUATE:
    case CALL_ARM:
    case CALL_DIRECTION: {
        SikShoulderPose pose;
        memset(&pose, SENTINEL_BYTE, sizeof pose);
        if (c->call == CALL_EVALUATE && c->inputs == 2)
            status = sik_solver_evaluate(solver, c->in[0], c->in[1], &pose);
        else if (c->call == CALL_ARM && c->inputs == 4)
            status = sik_solver_evaluate_arm(solver, quat_at(c->in), &pose);
        else if (c->call == CALL_DIRECTION && c->inputs == 3)
            status = sik_solver_evaluate_direction(solver, vec_at(c->in), &pose);
        memcpy(got, &pose, sizeof pose);
        *untouched = memcmp(&pose, sentinel, sizeof pose) == 0;
        break;
    }
    case CALL_JOINT_ANGLES: {
        SikShoulderPose pose;
        SikJointAngles angles;
        memset(&angles, SENTINEL_BYTE, sizeof angles);
        if (c->inputs == 12) {
            pose.sc = quat_at(c->in);
            pose.ac = quat_at(c->in + 4);
            pose.gh = quat_at(c->in + 8);
            status = sik_solver_joint_angles(solver, &pose, &angles);
        }
        memcpy(got, &angles, sizeof angles);
        *untouched = memcmp(&angles, sentinel, sizeof angles) == 0;
        break;
    }
    case CALL_AXES_QUAT: {
        SikQuat out;
        memset(&out, SENTINEL_BYTE, sizeof out);
        if (c->inputs == 6) status = sik_axes_convert_quat(quat_at(c->in + 2), (uint32_t)c->in[0], (uint32_t)c->in[1], &out);
        memcpy(got, &out, sizeof out);
        *untouched = memcmp(&out, sentinel, sizeof out) == 0;
        break;
    }
    case CALL_AXES_VEC3: {
        SikVec3 out;
        memset(&out, SENTINEL_BYTE, sizeof out);
        if (c->inputs == 5) status = sik_axes_convert_vec3(vec_at(c->in + 2), (uint32_t)c->in[0], (uint32_t)c->in[1], &out);
        memcpy(got, &out, sizeof out);
        *untouched = memcmp(&out, sentinel, sizeof out) == 0;
        break;
    }
    case CALL_RIG: {
        /* axes, flags, up, forward, four bones (7 each), elbow; then the
         * frame: thorax, upper arm, clavicle local, weight. */
        if (c->inputs != 2 + 3 + 3 + 28 + 3 + 13) break;
        SikRigDesc desc = sik_rig_desc_default();
        desc.axes = (uint32_t)c->in[0];
        desc.flags = (uint32_t)c->in[1];
        desc.up = vec_at(c->in + 2);
        desc.forward = vec_at(c->in + 5);
        desc.thorax = bone_at(c->in + 8);
        desc.clavicle = bone_at(c->in + 15);
        desc.scapula = bone_at(c->in + 22);
        desc.upper_arm = bone_at(c->in + 29);
        desc.elbow = vec_at(c->in + 36);
        SikRigInput input;
        input.thorax = quat_at(c->in + 39);
        input.upper_arm = quat_at(c->in + 43);
        input.clavicle_local = quat_at(c->in + 47);
        input.weight = c->in[51];
        SikRigOutput out;
        memset(&out, SENTINEL_BYTE, sizeof out);
        SikRig *rig = NULL;
        status = sik_rig_new(solver, &desc, &rig);
        if (status == SIK_OK) status = sik_rig_evaluate(rig, &input, &out);
        sik_rig_free(rig);
        memcpy(got, &out, sizeof out);
        *untouched = memcmp(&out, sentinel, sizeof out) == 0;
        break;
    }
    default:
        break;
    }
    return status;
}

/* The case's error against its tolerance: the largest ratio error / tolerance. */
static double case_error(const Case *c, const float *got, double *error) {
    double worst = 0.0;
    if (c->call == CALL_JOINT_ANGLES) {
        for (int k = 0; k < c->outputs; ++k) {
            double e = angle_difference(c->out[k], got[k]);
            worst = e > worst || e != e ? e : worst;
        }
    } else if (c->call == CALL_AXES_VEC3) {
        for (int k = 0; k < c->outputs; ++k) {
            double e = fabs((double)got[k] - c->out[k]);
            worst = e > worst || e != e ? e : worst;
        }
    } else {
        for (int k = 0; k + 3 < c->outputs; k += 4) {
            double e = rotation_angle(&c->out[k], &got[k]);
            worst = e > worst || e != e ? e : worst;
        }
    }
    *error = worst;
    return worst / c->tolerance;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: sik_conformance conformance/vectors.csv\n");
        return 2;
    }
    FILE *file = fopen(argv[1], "r");
    if (file == NULL) {
        fprintf(stderr, "sik_conformance: cannot open %s\n", argv[1]);
        return 2;
    }
    static char line[MAX_LINE], copy[MAX_LINE];
    SikSolver *solvers[3][2][2] = {{{NULL}}};
    long cases = 0, failed = 0, malformed = 0, per_call[CALL_COUNT] = {0};
    double worst_ratio[CALL_COUNT] = {0.0}, worst_error[CALL_COUNT] = {0.0};
    int shown = 0, header = 0, line_number = 0;
    while (fgets(line, sizeof line, file) != NULL) {
        ++line_number;
        if (line[0] == '#' || line[0] == '\n' || line[0] == '\r') continue;
        if (!header) {
            header = strncmp(line, "shoulder-ik-conformance,1", 25) == 0;
            if (!header) {
                fprintf(stderr, "sik_conformance: %s is not a version 1 conformance file\n", argv[1]);
                return 2;
            }
            continue;
        }
        memcpy(copy, line, sizeof line);
        Case c;
        if (!parse_case(line, &c) || c.interpolation > 2 || c.side > 1 || c.out_of_range > 1) {
            ++malformed;
            fprintf(stderr, "line %d: malformed: %s", line_number, copy);
            continue;
        }
        SikSolver **solver = &solvers[c.interpolation][c.side][c.out_of_range];
        if (*solver == NULL) {
            SikOptions options = sik_options_default();
            options.interpolation = c.interpolation;
            options.side = c.side;
            options.out_of_range = c.out_of_range;
            if (sik_solver_new(&options, solver) != SIK_OK) {
                fprintf(stderr, "sik_conformance: no solver: %s\n", sik_last_error_message());
                return 1;
            }
        }
        float got[MAX_FIELDS];
        int untouched = 0;
        const SikStatus status = run_case(&c, *solver, got, &untouched);
        ++cases;
        ++per_call[c.call];
        int ok = (int)status == c.status;
        double error = 0.0, ratio = 0.0;
        if (ok && status == SIK_OK) {
            ratio = case_error(&c, got, &error);
            ok = ratio <= 1.0;
            if (ratio > worst_ratio[c.call] || ratio != ratio) {
                worst_ratio[c.call] = ratio;
                worst_error[c.call] = error;
            }
        } else if (ok) {
            ok = untouched;
        }
        if (!ok) {
            ++failed;
            if (shown++ < MAX_SHOWN) {
                fprintf(stderr, "line %d FAILED: %sgot status %d (%s)%s", line_number, copy, (int)status, sik_status_name((int32_t)status),
                        status == SIK_OK ? ", outputs" : (untouched ? "\n" : ", output written on failure\n"));
                if (status == SIK_OK) {
                    for (int k = 0; k < c.outputs; ++k) fprintf(stderr, " %.9g", got[k]);
                    fprintf(stderr, "; error %.3g (tolerance %.3g)\n", error, c.tolerance);
                }
            }
        }
    }
    fclose(file);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k) sik_solver_free(solvers[i][j][k]);
    for (int k = 0; k < CALL_COUNT; ++k) {
        printf("  %-20s %5ld cases, worst error %.2e (%.1f%% of its tolerance)\n", call_names[k], per_call[k], worst_error[k],
               100.0 * worst_ratio[k]);
    }
    printf("sik_conformance: %ld cases, %ld failed, %ld malformed (library %u.%u.%u)\n", cases, failed, malformed,
           sik_version() >> 16, (sik_version() >> 8) & 0xff, sik_version() & 0xff);
    return failed == 0 && malformed == 0 && cases > 0 ? 0 : 1;
}
