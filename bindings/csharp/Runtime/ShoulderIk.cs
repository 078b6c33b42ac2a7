// SPDX-License-Identifier: MIT OR Apache-2.0
// C# bindings of the shoulder-ik C API (include/shoulder_ik.h), for Unity
// (P/Invoke) and any .NET or Mono program.
//
// Conventions are the C API's: angles in degrees, quaternions (x, y, z, w) in
// ISB axes (x anterior, y superior, z right, right-handed). Unity's axes are
// x right, y up, z forward (left-handed): convert with Axes.Convert(...,
// AxesKind.Isb, AxesKind.Unity) before handing rotations to Transforms.
//
// The native library: libshoulder_ik.so (Linux), shoulder_ik.dll (Windows),
// libshoulder_ik.dylib (macOS); in Unity under Runtime/Plugins/<platform>/.
using System;
using System.Runtime.InteropServices;
using System.Text;

namespace ShoulderIk
{
    /// <summary>A unit quaternion, (x, y, z, w) like the C API.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Quat
    {
        public float X, Y, Z, W;
        public Quat(float x, float y, float z, float w) { X = x; Y = y; Z = z; W = w; }
        public override string ToString() { return string.Format("({0:F5}, {1:F5}, {2:F5}, {3:F5})", X, Y, Z, W); }
    }

    /// <summary>A 3D vector.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Vec3
    {
        public float X, Y, Z;
        public Vec3(float x, float y, float z) { X = x; Y = y; Z = z; }
    }

    /// <summary>SC (clavicle in thorax), AC (scapula in clavicle), GH (humerus in scapula).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct ShoulderPose
    {
        public Quat Sc, Ac, Gh;
    }

    /// <summary>Joint angles in degrees, in the table's Euler sequences.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct JointAngles
    {
        public float Sc0, Sc1, Sc2, Ac0, Ac1, Ac2, Gh0, Gh1, Gh2;
    }

    public enum Interpolation : uint { SeedSquad = 0, Slerp = 1, C1Squad = 2 }
    public enum Side : uint { Right = 0, Left = 1 }
    public enum OutOfRange : uint { Clamp = 0, Reject = 1 }
    public enum AxesKind : uint { Isb = 0, Unity = 1, Unreal = 2, Gltf = 3 }

    /// <summary>The C API's status codes (values fixed forever).</summary>
    public enum Status : int
    {
        Ok = 0,
        NullArgument = 1,
        NotFinite = 2,
        OutOfRange = 3,
        InvalidTable = 4,
        InvalidOptions = 5,
        InternalPanic = 6,
        ZeroLength = 7,
        InvalidRig = 8,
        InvalidArgument = 9,
    }

    /// <summary>
    /// How a solver is built (SikOptions). StructSize is sizeof(SikOptions);
    /// Default sets it, and the calls fill it in when it is left 0.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Options
    {
        public uint StructSize;
        public Interpolation Interpolation;
        public Side Side;
        public OutOfRange OutOfRange;
        public static Options Default { get { return Native.sik_options_default(); } }

        /// <summary>This copy with StructSize set when it was left 0.</summary>
        internal Options Sized()
        {
            Options sized = this;
            if (sized.StructSize == 0) sized.StructSize = (uint)Marshal.SizeOf(typeof(Options));
            return sized;
        }
    }

    /// <summary>One bone of a bind pose (SikBone): model-space rotation and position, the rig's axes.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Bone
    {
        public Quat Rotation;
        public Vec3 Position;
        public Bone(Quat rotation, Vec3 position) { Rotation = rotation; Position = position; }
    }

    /// <summary>
    /// A rig's bind pose (SikRigDesc). Start from RigDesc.Default, which sets
    /// StructSize; Up and Forward (0, 0, 0) take the axes' defaults.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct RigDesc
    {
        public uint StructSize;
        public AxesKind Axes;
        public uint Flags;
        public Vec3 Up;
        public Vec3 Forward;
        public Bone Thorax;
        public Bone Clavicle;
        public Bone Scapula;
        public Bone UpperArm;
        public Vec3 Elbow;
        /// <summary>SIK_RIG_HAS_SCAPULA: a scapula bone sits between the clavicle and the upper arm.</summary>
        public const uint HasScapula = 1;
        public static RigDesc Default { get { return Native.sik_rig_desc_default(); } }
    }

    /// <summary>One frame for one side (SikRigInput), the rig's axes.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct RigInput
    {
        public Quat Thorax;
        public Quat UpperArm;
        public Quat ClavicleLocal;
        public float Weight;
    }

    /// <summary>Local rotations to write into the skeleton (SikRigOutput), the rig's axes.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct RigOutput
    {
        public Quat ClavicleLocal;
        public Quat ScapulaLocal;
        public Quat UpperArmLocal;
    }

    /// <summary>A failed call: its status and the library's message.</summary>
    public class ShoulderIkException : Exception
    {
        public Status Status { get; private set; }
        public ShoulderIkException(Status status, string message) : base(status + ": " + message) { Status = status; }
    }

    /// <summary>Owns a native solver; released by Dispose or the finalizer.</summary>
    public sealed class SolverHandle : SafeHandle
    {
        public SolverHandle() : base(IntPtr.Zero, true) { }
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
        protected override bool ReleaseHandle() { Native.sik_solver_free(handle); return true; }
    }

    /// <summary>Owns a native rig; released by Dispose or the finalizer.</summary>
    public sealed class RigHandle : SafeHandle
    {
        public RigHandle() : base(IntPtr.Zero, true) { }
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
        protected override bool ReleaseHandle() { Native.sik_rig_free(handle); return true; }
    }

    internal static class Native
    {
        // Desktop players and the editor load shoulder_ik.dll / libshoulder_ik.so
        // from the package's Runtime/Plugins/<OS>/<CPU>/; iOS links the static
        // library into the player, whose symbols P/Invoke finds as __Internal.
#if UNITY_IOS && !UNITY_EDITOR
        const string Library = "__Internal";
#else
        const string Library = "shoulder_ik";
#endif

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Options sik_options_default();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_new(ref Options options, out SolverHandle solver);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_new_from_table(byte[] text, UIntPtr length, ref Options options, out SolverHandle solver);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern void sik_solver_free(IntPtr solver);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate(SolverHandle solver, float elevationDeg, float planeDeg, out ShoulderPose pose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate_arm(SolverHandle solver, Quat humerusInThorax, out ShoulderPose pose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate_direction(SolverHandle solver, Vec3 humerusAxisInThorax, out ShoulderPose pose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate_batch(SolverHandle solver, float[] elevationDeg, float[] planeDeg, UIntPtr count, [Out] ShoulderPose[] poses);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate_arm_batch(SolverHandle solver, Quat[] humeri, UIntPtr count, [Out] ShoulderPose[] poses);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_evaluate_direction_batch(SolverHandle solver, Vec3[] directions, UIntPtr count, [Out] ShoulderPose[] poses);
        // Span forms: the first element by reference (pinned for the call).
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, EntryPoint = "sik_solver_evaluate_batch")]
        internal static extern Status sik_solver_evaluate_batch_ref(SolverHandle solver, ref float elevationDeg, ref float planeDeg, UIntPtr count, ref ShoulderPose poses);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, EntryPoint = "sik_solver_evaluate_arm_batch")]
        internal static extern Status sik_solver_evaluate_arm_batch_ref(SolverHandle solver, ref Quat humeri, UIntPtr count, ref ShoulderPose poses);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, EntryPoint = "sik_solver_evaluate_direction_batch")]
        internal static extern Status sik_solver_evaluate_direction_batch_ref(SolverHandle solver, ref Vec3 directions, UIntPtr count, ref ShoulderPose poses);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_solver_joint_angles(SolverHandle solver, ref ShoulderPose pose, out JointAngles angles);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_axes_convert_quat(Quat q, AxesKind from, AxesKind to, out Quat result);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_axes_convert_vec3(Vec3 v, AxesKind from, AxesKind to, out Vec3 result);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern RigDesc sik_rig_desc_default();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_rig_new(SolverHandle solver, ref RigDesc desc, out RigHandle rig);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_rig_evaluate(RigHandle rig, ref RigInput input, out RigOutput output);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status sik_rig_evaluate_batch(RigHandle rig, RigInput[] inputs, UIntPtr count, [Out] RigOutput[] outputs);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, EntryPoint = "sik_rig_evaluate_batch")]
        internal static extern Status sik_rig_evaluate_batch_ref(RigHandle rig, ref RigInput inputs, UIntPtr count, ref RigOutput outputs);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, EntryPoint = "sik_rig_evaluate")]
        internal static extern Status sik_rig_evaluate_unmanaged(IntPtr rig, ref RigInput input, out RigOutput output);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern void sik_rig_free(IntPtr rig);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern IntPtr sik_last_error_message();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern uint sik_version();

        /// <summary>Throws unless the status is Ok; the message is read on the failing thread.</summary>
        internal static void Check(Status status)
        {
            if (status != Status.Ok) throw new ShoulderIkException(status, LastError());
        }

        internal static string LastError()
        {
            IntPtr text = sik_last_error_message();
            int length = 0;
            while (Marshal.ReadByte(text, length) != 0) length++;
            byte[] bytes = new byte[length];
            Marshal.Copy(text, bytes, 0, length);
            return Encoding.UTF8.GetString(bytes);
        }
    }

    /// <summary>
    /// An immutable shoulder solver. Thread-safe: any number of threads may
    /// evaluate one solver at once. Dispose it (or let the finalizer) to free it.
    /// </summary>
    public sealed class Solver : IDisposable
    {
        readonly SolverHandle handle;

        /// <summary>(major &lt;&lt; 16) | (minor &lt;&lt; 8) | patch of the loaded library.</summary>
        public static uint Version { get { return Native.sik_version(); } }

        /// <summary>A solver on the table embedded in the library.</summary>
        public Solver() : this(Options.Default) { }

        public Solver(Options options)
        {
            CheckLibraryVersion();
            options = options.Sized();
            Native.Check(Native.sik_solver_new(ref options, out handle));
        }

        /// <summary>The ABI version these bindings were written for.</summary>
        public const uint BindingsVersionMajor = 0, BindingsVersionMinor = 2;

        /// <summary>
        /// Whether the loaded library keeps the ABI of these bindings: the same
        /// major version and at least their minor (from 1.0), the same minor before 1.0.
        /// </summary>
        public static bool LibraryIsCompatible
        {
            get
            {
                uint major = Version >> 16, minor = (Version >> 8) & 0xff;
                if (major != BindingsVersionMajor) return false;
                return major == 0 ? minor == BindingsVersionMinor : minor >= BindingsVersionMinor;
            }
        }

        static void CheckLibraryVersion()
        {
            if (!LibraryIsCompatible)
                throw new ShoulderIkException(Status.InvalidArgument, string.Format(
                    "the loaded library {0}.{1}.{2} does not keep the ABI of these bindings ({3}.{4})",
                    Version >> 16, (Version >> 8) & 0xff, Version & 0xff, BindingsVersionMajor, BindingsVersionMinor));
        }

        Solver(SolverHandle handle) { this.handle = handle; }

        /// <summary>A solver on a table in the shoulder-ik text format (data/README.md).</summary>
        public static Solver FromTable(string text, Options options)
        {
            CheckLibraryVersion();
            options = options.Sized();
            byte[] bytes = Encoding.UTF8.GetBytes(text);
            SolverHandle created;
            Native.Check(Native.sik_solver_new_from_table(bytes, (UIntPtr)bytes.Length, ref options, out created));
            return new Solver(created);
        }

        /// <summary>Paper mode: the pose for an elevation and plane of elevation (degrees).</summary>
        public ShoulderPose Evaluate(float elevationDeg, float planeDeg)
        {
            ShoulderPose pose;
            Native.Check(Native.sik_solver_evaluate(handle, elevationDeg, planeDeg, out pose));
            return pose;
        }

        /// <summary>Arm mode: the pose whose chain Sc * Ac * Gh is exactly the humerus orientation.</summary>
        public ShoulderPose EvaluateArm(Quat humerusInThorax)
        {
            ShoulderPose pose;
            Native.Check(Native.sik_solver_evaluate_arm(handle, humerusInThorax, out pose));
            return pose;
        }

        /// <summary>Arm mode from the GH-to-elbow direction in thorax axes.</summary>
        public ShoulderPose EvaluateDirection(Vec3 humerusAxisInThorax)
        {
            ShoulderPose pose;
            Native.Check(Native.sik_solver_evaluate_direction(handle, humerusAxisInThorax, out pose));
            return pose;
        }

        /// <summary>Paper mode for arrays of equal length; all or nothing (see the C API).</summary>
        public void EvaluateBatch(float[] elevationDeg, float[] planeDeg, ShoulderPose[] poses)
        {
            if (elevationDeg == null || planeDeg == null || poses == null) throw new ArgumentNullException();
            if (elevationDeg.Length != planeDeg.Length || poses.Length != elevationDeg.Length)
                throw new ArgumentException("the arrays differ in length");
            Native.Check(Native.sik_solver_evaluate_batch(handle, elevationDeg, planeDeg, (UIntPtr)poses.Length, poses));
        }

        /// <summary>Arm mode for an array of humerus orientations; all or nothing.</summary>
        public void EvaluateArmBatch(Quat[] humeri, ShoulderPose[] poses)
        {
            if (humeri == null || poses == null) throw new ArgumentNullException();
            if (humeri.Length != poses.Length) throw new ArgumentException("the arrays differ in length");
            Native.Check(Native.sik_solver_evaluate_arm_batch(handle, humeri, (UIntPtr)poses.Length, poses));
        }

        /// <summary>Arm mode for an array of humerus directions (GH to elbow, thorax axes); all or nothing.</summary>
        public void EvaluateDirectionBatch(Vec3[] directions, ShoulderPose[] poses)
        {
            if (directions == null || poses == null) throw new ArgumentNullException();
            if (directions.Length != poses.Length) throw new ArgumentException("the arrays differ in length");
            Native.Check(Native.sik_solver_evaluate_direction_batch(handle, directions, (UIntPtr)poses.Length, poses));
        }

        /// <summary>Paper mode over spans of equal length (no copies); all or nothing.</summary>
        public void EvaluateBatch(ReadOnlySpan<float> elevationDeg, ReadOnlySpan<float> planeDeg, Span<ShoulderPose> poses)
        {
            if (elevationDeg.Length != planeDeg.Length || poses.Length != elevationDeg.Length)
                throw new ArgumentException("the spans differ in length");
            if (poses.Length == 0) return;
            Native.Check(Native.sik_solver_evaluate_batch_ref(handle,
                ref MemoryMarshal.GetReference(elevationDeg), ref MemoryMarshal.GetReference(planeDeg),
                (UIntPtr)poses.Length, ref MemoryMarshal.GetReference(poses)));
        }

        /// <summary>Arm mode over spans of equal length (no copies); all or nothing.</summary>
        public void EvaluateArmBatch(ReadOnlySpan<Quat> humeri, Span<ShoulderPose> poses)
        {
            if (humeri.Length != poses.Length) throw new ArgumentException("the spans differ in length");
            if (poses.Length == 0) return;
            Native.Check(Native.sik_solver_evaluate_arm_batch_ref(handle,
                ref MemoryMarshal.GetReference(humeri), (UIntPtr)poses.Length, ref MemoryMarshal.GetReference(poses)));
        }

        /// <summary>Arm mode over spans of humerus directions (no copies); all or nothing.</summary>
        public void EvaluateDirectionBatch(ReadOnlySpan<Vec3> directions, Span<ShoulderPose> poses)
        {
            if (directions.Length != poses.Length) throw new ArgumentException("the spans differ in length");
            if (poses.Length == 0) return;
            Native.Check(Native.sik_solver_evaluate_direction_batch_ref(handle,
                ref MemoryMarshal.GetReference(directions), (UIntPtr)poses.Length, ref MemoryMarshal.GetReference(poses)));
        }

        /// <summary>The pose's joint angles in degrees, in the table's Euler sequences.</summary>
        public JointAngles JointAngles(ShoulderPose pose)
        {
            JointAngles angles;
            Native.Check(Native.sik_solver_joint_angles(handle, ref pose, out angles));
            return angles;
        }

        public void Dispose() { handle.Dispose(); }

        internal SolverHandle Handle { get { return handle; } }
    }

    /// <summary>
    /// Rig mode: a game skeleton's bind pose in, local bone rotations out
    /// (sik_rig_new). The rig keeps its own copy of the solver, which may be
    /// disposed first. Thread-safe like the solver.
    /// </summary>
    public sealed class Rig : IDisposable
    {
        readonly RigHandle handle;

        /// <summary>A rig for the solver's side; start desc from RigDesc.Default.</summary>
        public Rig(Solver solver, RigDesc desc)
        {
            if (solver == null) throw new ArgumentNullException("solver");
            if (desc.StructSize == 0) desc.StructSize = (uint)Marshal.SizeOf(typeof(RigDesc));
            Native.Check(Native.sik_rig_new(solver.Handle, ref desc, out handle));
        }

        /// <summary>One frame: the clavicle, scapula and upper arm local rotations.</summary>
        public RigOutput Evaluate(RigInput input)
        {
            RigOutput output;
            Native.Check(Native.sik_rig_evaluate(handle, ref input, out output));
            return output;
        }

        /// <summary>Many frames or characters; all or nothing.</summary>
        public void EvaluateBatch(RigInput[] inputs, RigOutput[] outputs)
        {
            if (inputs == null || outputs == null) throw new ArgumentNullException();
            if (inputs.Length != outputs.Length) throw new ArgumentException("the arrays differ in length");
            Native.Check(Native.sik_rig_evaluate_batch(handle, inputs, (UIntPtr)inputs.Length, outputs));
        }

        /// <summary>Many frames or characters over spans (no copies); all or nothing.</summary>
        public void EvaluateBatch(ReadOnlySpan<RigInput> inputs, Span<RigOutput> outputs)
        {
            if (inputs.Length != outputs.Length) throw new ArgumentException("the spans differ in length");
            if (inputs.Length == 0) return;
            Native.Check(Native.sik_rig_evaluate_batch_ref(handle, ref MemoryMarshal.GetReference(inputs),
                (UIntPtr)inputs.Length, ref MemoryMarshal.GetReference(outputs)));
        }

        /// <summary>
        /// The rig as a plain pointer, for code that may hold no managed
        /// reference (Unity's animation and C# jobs, whose structs must be
        /// blittable). Valid while this Rig is alive and not disposed: whoever
        /// hands it to jobs keeps the Rig until they are done.
        /// </summary>
        public UnmanagedRig Unmanaged { get { return new UnmanagedRig(handle.DangerousGetHandle()); } }

        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>
    /// A Rig's native pointer (Rig.Unmanaged), blittable, for jobs: no
    /// exceptions, no allocation. Valid only while its Rig is alive and not
    /// disposed (the Rig's owner keeps it); thread-safe like the Rig.
    /// default(UnmanagedRig) is no rig: TryEvaluate returns NullArgument.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct UnmanagedRig : IEquatable<UnmanagedRig>
    {
        readonly IntPtr pointer;

        internal UnmanagedRig(IntPtr pointer) { this.pointer = pointer; }

        /// <summary>Whether it points at a rig (not default(UnmanagedRig)).</summary>
        public bool IsCreated { get { return pointer != IntPtr.Zero; } }

        /// <summary>
        /// Rig.Evaluate without an exception: the status (Ok, or why not, the
        /// message then in LastError on this thread); output written only on Ok.
        /// </summary>
        public Status TryEvaluate(ref RigInput input, out RigOutput output)
        {
            return Native.sik_rig_evaluate_unmanaged(pointer, ref input, out output);
        }

        /// <summary>The message of this thread's last failed call.</summary>
        public static string LastError() { return Native.LastError(); }

        /// <summary>The same rig (for keeping rigs by their pointers).</summary>
        public bool Equals(UnmanagedRig other) { return pointer == other.pointer; }
        public override bool Equals(object other) { return other is UnmanagedRig && Equals((UnmanagedRig)other); }
        public override int GetHashCode() { return pointer.GetHashCode(); }
    }

    /// <summary>Re-expresses rotations and vectors between ISB and engine axes.</summary>
    public static class Axes
    {
        public static Quat Convert(Quat q, AxesKind from, AxesKind to)
        {
            Quat result;
            Native.Check(Native.sik_axes_convert_quat(q, from, to, out result));
            return result;
        }

        public static Vec3 Convert(Vec3 v, AxesKind from, AxesKind to)
        {
            Vec3 result;
            Native.Check(Native.sik_axes_convert_vec3(v, from, to, out result));
            return result;
        }
    }
}
