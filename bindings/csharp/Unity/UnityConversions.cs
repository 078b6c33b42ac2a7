// SPDX-License-Identifier: MIT OR Apache-2.0
// UnityEngine.Quaternion and Vector3 beside the bindings' Quat and Vec3.
using UnityEngine;

namespace ShoulderIk
{
    /// <summary>
    /// Conversions between Unity's types and the bindings'. ToSik/ToUnity copy
    /// the components (the axes stay Unity's: for rig mode, whose rigs take
    /// AxesKind.Unity). IsbFromUnity/UnityFromIsb also change the axes, for
    /// the solver's own calls (EvaluateArm, EvaluateDirection), which take
    /// the anatomical ISB frame (x forward, y up, z right).
    /// </summary>
    public static class UnityConversions
    {
        public static Quat ToSik(this Quaternion q) { return new Quat(q.x, q.y, q.z, q.w); }
        public static Quaternion ToUnity(this Quat q) { return new Quaternion(q.X, q.Y, q.Z, q.W); }
        public static Vec3 ToSik(this Vector3 v) { return new Vec3(v.x, v.y, v.z); }
        public static Vector3 ToUnity(this Vec3 v) { return new Vector3(v.X, v.Y, v.Z); }

        /// <summary>A rotation in Unity axes (a character's own space), in ISB axes.</summary>
        public static Quat IsbFromUnity(this Quaternion q) { return Axes.Convert(q.ToSik(), AxesKind.Unity, AxesKind.Isb); }
        /// <summary>A vector in Unity axes, in ISB axes.</summary>
        public static Vec3 IsbFromUnity(this Vector3 v) { return Axes.Convert(v.ToSik(), AxesKind.Unity, AxesKind.Isb); }
        /// <summary>A rotation in ISB axes, in Unity axes.</summary>
        public static Quaternion UnityFromIsb(this Quat q) { return Axes.Convert(q, AxesKind.Isb, AxesKind.Unity).ToUnity(); }
        /// <summary>A vector in ISB axes, in Unity axes.</summary>
        public static Vector3 UnityFromIsb(this Vec3 v) { return Axes.Convert(v, AxesKind.Isb, AxesKind.Unity).ToUnity(); }
    }
}
