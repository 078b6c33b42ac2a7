/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* File-scope support for the documentation's code snippets, compiled as
 * programs by readme_snippets.cmake: what every snippet may call, and the
 * checks its epilogue makes. */
#ifndef SIK_SNIPPET_SUPPORT_H
#define SIK_SNIPPET_SUPPORT_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <shoulder_ik.h>

/* a · b for quaternions (x, y, z, w). */
static inline SikQuat snippet_mul(SikQuat a, SikQuat b) {
    SikQuat q;
    q.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    q.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    q.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    q.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    return q;
}

/* The angle between two rotations (radians), either sign of either. */
static inline double snippet_angle(SikQuat a, SikQuat b) {
    double dot = (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z + (double)a.w * b.w;
    double la = sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z + (double)a.w * a.w);
    double lb = sqrt((double)b.x * b.x + (double)b.y * b.y + (double)b.z * b.z + (double)b.w * b.w);
    double c = fabs(dot) / (la * lb);
    return 2.0 * acos(c > 1.0 ? 1.0 : c);
}

/* A rotation by angle_deg about the unit axis (x, y, z). */
static inline SikQuat snippet_axis_angle(float x, float y, float z, float angle_deg) {
    double half = angle_deg * 3.14159265358979323846 / 360.0;
    SikQuat q;
    q.x = (float)(x * sin(half));
    q.y = (float)(y * sin(half));
    q.z = (float)(z * sin(half));
    q.w = (float)cos(half);
    return q;
}

#endif
