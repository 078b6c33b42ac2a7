// SPDX-License-Identifier: MIT OR Apache-2.0
// Tests of the C# bindings on Mono against the built library: layouts,
// nodes of the shipped table (parsed here, independently), golden values,
// errors as exceptions, batches, arm mode and engine axes.
// Usage: mono csharp_mono.exe PATH/TO/data/ludewig2009.csv (built by this folder's CMakeLists.txt)
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using ShoulderIk;

static class ShoulderIkTests
{
    static int checks, failures;

    static void Check(bool condition, string what)
    {
        checks++;
        if (!condition) { failures++; Console.Error.WriteLine("CHECK failed: " + what); }
    }

    static void Throws(Action call, Status expected, string fragment)
    {
        checks++;
        try { call(); failures++; Console.Error.WriteLine("expected " + expected); }
        catch (ShoulderIkException e)
        {
            if (e.Status != expected || !e.Message.Contains(fragment))
            { failures++; Console.Error.WriteLine("got " + e.Status + ": " + e.Message); }
        }
    }

    // Quaternions in double, (x, y, z, w).
    static double[] Mul(double[] a, double[] b)
    {
        return new double[] {
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] };
    }

    static double[] Axis(char axis, double degrees)
    {
        double h = degrees * Math.PI / 360.0, s = Math.Sin(h);
        return new double[] { axis == 'X' ? s : 0, axis == 'Y' ? s : 0, axis == 'Z' ? s : 0, Math.Cos(h) };
    }

    static double[] D(Quat q) { return new double[] { q.X, q.Y, q.Z, q.W }; }

    // v rotated by the unit quaternion q: q · (v, 0) · q⁻¹.
    static double[] Rotate(double[] q, double[] v)
    {
        double[] r = Mul(Mul(q, new double[] { v[0], v[1], v[2], 0 }), new double[] { -q[0], -q[1], -q[2], q[3] });
        return new double[] { r[0], r[1], r[2] };
    }

    static double Angle(double[] a, double[] b)
    {
        double[] d = Mul(new double[] { -a[0], -a[1], -a[2], a[3] }, b);
        return 2.0 * Math.Atan2(Math.Sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), Math.Abs(d[3]));
    }

    static int Main(string[] args)
    {
        Check(Marshal.SizeOf(typeof(Quat)) == 16 && Marshal.SizeOf(typeof(Vec3)) == 12, "Quat and Vec3 sizes");
        Check(Marshal.SizeOf(typeof(ShoulderPose)) == 48 && Marshal.SizeOf(typeof(Options)) == 16, "pose and options sizes");
        Check(Marshal.SizeOf(typeof(JointAngles)) == 36, "joint angles size");
        Check((Solver.Version >> 16) == 0 && ((Solver.Version >> 8) & 0xff) == 2, "version 0.2");
        Check(Solver.LibraryIsCompatible, "the library keeps the bindings' ABI");
        Check(Options.Default.StructSize == 16, "Options.Default sets StructSize");
        {
            // Options filled by hand (StructSize left 0) work; a wrong size is refused.
            var byHand = new Options { Interpolation = Interpolation.Slerp };
            using (var slerp = new Solver(byHand)) Check(slerp.Evaluate(60, 40).Sc.W != 0, "options by hand");
            var wrong = Options.Default;
            wrong.StructSize = 12;
            try { new Solver(wrong); Check(false, "wrong StructSize accepted"); }
            catch (ShoulderIkException e) { Check(e.Status == Status.InvalidOptions && e.Message.Contains("struct_size"), "wrong StructSize: " + e.Message); }
        }

        // The shipped table, read here.
        var sequences = new Dictionary<string, string>();
        var columns = new Dictionary<string, string[]>();
        string[] names = null;
        var rows = new List<double[]>();
        foreach (string raw in File.ReadAllLines(args[0]))
        {
            string line = raw.Trim();
            if (line.Length == 0 || line[0] == '#') continue;
            string[] f = line.Split(',');
            if (f[0] == "joint") { sequences[f[1]] = f[2]; columns[f[1]] = new[] { f[3], f[4], f[5] }; }
            else if (f[0] == "columns") { names = new string[f.Length - 1]; Array.Copy(f, 1, names, 0, names.Length); }
            else if (f[0] != "shoulder-ik-table" && f[0] != "unit")
                rows.Add(Array.ConvertAll(f, v => double.Parse(v, System.Globalization.CultureInfo.InvariantCulture)));
        }
        Check(rows.Count == 57, "57 rows");
        using (var solver = new Solver())
        {
            double worst = 0;
            foreach (double[] row in rows)
            {
                ShoulderPose pose = solver.Evaluate((float)row[Array.IndexOf(names, "elevation_deg")], (float)row[Array.IndexOf(names, "plane_deg")]);
                Quat[] got = { pose.Sc, pose.Ac, pose.Gh };
                string[] joints = { "SC", "AC", "GH" };
                for (int j = 0; j < 3; j++)
                {
                    string s = sequences[joints[j]];
                    double[] q = Axis(s[0], row[Array.IndexOf(names, columns[joints[j]][0])]);
                    q = Mul(q, Axis(s[2], row[Array.IndexOf(names, columns[joints[j]][1])]));
                    q = Mul(q, Axis(s[5], row[Array.IndexOf(names, columns[joints[j]][2])]));
                    worst = Math.Max(worst, Angle(q, D(got[j])));
                }
            }
            Check(worst <= 1e-5, "nodes within 1e-5 rad, worst " + worst);
            Console.WriteLine("csharp: 57 nodes x 3 joints, worst error " + worst.ToString("E2") + " rad");

            // Golden values at scapular 90 (docs/conventions.md).
            ShoulderPose golden = solver.Evaluate(90f, 40f);
            Check(Math.Abs(golden.Gh.X + 0.3938) < 1e-4 && Math.Abs(golden.Gh.W - 0.7894) < 1e-4, "golden GH");
            Check(Math.Abs(golden.Sc.Y + 0.2536) < 1e-4 && Math.Abs(golden.Ac.Y - 0.5227) < 1e-4, "golden SC, AC");
            JointAngles angles = solver.JointAngles(golden);
            Check(Math.Abs(angles.Sc0 + 32.0) < 1e-3 && Math.Abs(angles.Gh2 + 56.0) < 1e-3, "joint angles");

            // Errors become exceptions with the status and the message.
            Throws(() => solver.Evaluate(float.NaN, 40f), Status.NotFinite, "not finite");
            Throws(() => Solver.FromTable("shoulder-ik-table,1\nunit,deg\n", Options.Default), Status.InvalidTable, "line 2");
            Throws(() => new Solver(new Options { Interpolation = (Interpolation)9 }), Status.InvalidOptions, "interpolation");
            Throws(() => solver.EvaluateDirection(new Vec3(0, 0, 0)), Status.ZeroLength, "zero");
            using (var reject = new Solver(new Options { OutOfRange = OutOfRange.Reject }))
                Throws(() => reject.Evaluate(10f, 40f), Status.OutOfRange, "outside the table");

            // Batches equal single calls; a bad element writes nothing.
            int n = 500;
            var elevations = new float[n];
            var planes = new float[n];
            for (int i = 0; i < n; i++) { elevations[i] = 30f + (i * 0.618f % 1f) * 90f; planes[i] = (i * 0.755f % 1f) * 90f; }
            var poses = new ShoulderPose[n];
            solver.EvaluateBatch(elevations, planes, poses);
            bool same = true;
            for (int i = 0; i < n; i++)
            {
                ShoulderPose one = solver.Evaluate(elevations[i], planes[i]);
                same &= one.Sc.Equals(poses[i].Sc) && one.Ac.Equals(poses[i].Ac) && one.Gh.Equals(poses[i].Gh);
            }
            Check(same, "batch equals single calls");
            // The span form, over a slice of the arrays, writes the same poses.
            var spanPoses = new ShoulderPose[100];
            solver.EvaluateBatch(new ReadOnlySpan<float>(elevations, 200, 100), new ReadOnlySpan<float>(planes, 200, 100), spanPoses.AsSpan());
            bool spanSame = true;
            for (int i = 0; i < 100; i++) spanSame &= spanPoses[i].Gh.Equals(poses[200 + i].Gh) && spanPoses[i].Sc.Equals(poses[200 + i].Sc);
            Check(spanSame, "span batch equals array batch");
            var untouched = new ShoulderPose[n];
            elevations[123] = float.PositiveInfinity;
            Throws(() => solver.EvaluateBatch(elevations, planes, untouched), Status.NotFinite, "element 123");
            Check(untouched[0].Sc.W == 0 && untouched[n - 1].Gh.W == 0, "a failed batch writes nothing");

            // Arm mode: the chain is the humerus asked for.
            var humeri = new Quat[n];
            for (int i = 0; i < n; i++)
            {
                double[] h = Mul(Mul(D(poses[i].Sc), D(poses[i].Ac)), D(poses[i].Gh));
                humeri[i] = new Quat((float)h[0], (float)h[1], (float)h[2], (float)h[3]);
            }
            var armPoses = new ShoulderPose[n];
            solver.EvaluateArmBatch(humeri, armPoses);
            var spanArm = new ShoulderPose[n];
            solver.EvaluateArmBatch(new ReadOnlySpan<Quat>(humeri), new Span<ShoulderPose>(spanArm));
            Check(spanArm[7].Ac.Equals(armPoses[7].Ac) && spanArm[n - 1].Gh.Equals(armPoses[n - 1].Gh), "span arm batch");
            double worstArm = 0;
            for (int i = 0; i < n; i++)
                worstArm = Math.Max(worstArm, Angle(Mul(Mul(D(armPoses[i].Sc), D(armPoses[i].Ac)), D(armPoses[i].Gh)), D(humeri[i])));
            Check(worstArm <= 2e-5, "arm chain equals input, worst " + worstArm);

            // Directions: the batch is the single calls, arrays and spans alike.
            var directions = new Vec3[n];
            for (int i = 0; i < n; i++)
            {
                double[] d = Rotate(D(humeri[i]), new double[] { 0, -1, 0 });
                directions[i] = new Vec3((float)d[0], (float)d[1], (float)d[2]);
            }
            var pointed = new ShoulderPose[n];
            solver.EvaluateDirectionBatch(directions, pointed);
            var spanPointed = new ShoulderPose[n];
            solver.EvaluateDirectionBatch(new ReadOnlySpan<Vec3>(directions), new Span<ShoulderPose>(spanPointed));
            bool sameAsSingles = true;
            for (int i = 0; i < n; i++)
            {
                ShoulderPose one = solver.EvaluateDirection(directions[i]);
                sameAsSingles &= one.Sc.Equals(pointed[i].Sc) && one.Ac.Equals(pointed[i].Ac) && one.Gh.Equals(pointed[i].Gh)
                    && spanPointed[i].Gh.Equals(pointed[i].Gh);
            }
            Check(sameAsSingles, "direction batch equals single calls");
            directions[9] = new Vec3(0, 0, 0);
            Throws(() => solver.EvaluateDirectionBatch(directions, pointed), Status.ZeroLength, "element 9");

            // Engine axes: ISB forward is Unity +z; ISB right is Unity +x.
            Vec3 forward = Axes.Convert(new Vec3(1, 0, 0), AxesKind.Isb, AxesKind.Unity);
            Vec3 right = Axes.Convert(new Vec3(0, 0, 1), AxesKind.Isb, AxesKind.Unity);
            Check(forward.Z == 1 && right.X == 1, "Unity axes");
            Quat back = Axes.Convert(Axes.Convert(golden.Ac, AxesKind.Isb, AxesKind.Unreal), AxesKind.Unreal, AxesKind.Isb);
            Check(Angle(D(back), D(golden.Ac)) < 1e-6, "axes round trip");
        }

        // Rig mode: a Unity-axes T-pose rig (x right, y up, z forward), right side.
        {
            Check(Marshal.SizeOf(typeof(RigDesc)) == 160 && Marshal.SizeOf(typeof(RigInput)) == 52
                  && Marshal.SizeOf(typeof(RigOutput)) == 48, "rig struct sizes");
            var identity = new Quat(0, 0, 0, 1);
            RigDesc desc = RigDesc.Default;
            Check(desc.StructSize == 160, "RigDesc.Default sets StructSize");
            desc.Axes = AxesKind.Unity;
            desc.Thorax = new Bone(identity, new Vec3(0, 1.30f, -0.06f));
            desc.Clavicle = new Bone(identity, new Vec3(0.025f, 1.42f, 0.02f));
            desc.UpperArm = new Bone(identity, new Vec3(0.19f, 1.43f, -0.02f));
            desc.Elbow = new Vec3(0.48f, 1.43f, -0.02f);
            Rig rig;
            using (var solver = new Solver()) rig = new Rig(solver, desc); // the rig outlives its solver
            var bind = new RigInput { Thorax = identity, UpperArm = identity, ClavicleLocal = identity, Weight = 1 };
            RigOutput atBind = rig.Evaluate(bind);
            Check(Angle(D(atBind.ClavicleLocal), D(identity)) < 1e-5 && Angle(D(atBind.UpperArmLocal), D(identity)) < 1e-5,
                  "rig: the bind replays");
            // Raise the arm 80 degrees about Unity's forward axis: the arm goes there, the clavicle moves.
            double half = 80.0 * Math.PI / 360.0;
            var raised = new RigInput { Thorax = identity, UpperArm = new Quat(0, 0, (float)Math.Sin(half), (float)Math.Cos(half)),
                                        ClavicleLocal = identity, Weight = 1 };
            RigOutput up = rig.Evaluate(raised);
            double[] applied = Mul(Mul(D(up.ClavicleLocal), D(up.ScapulaLocal)), D(up.UpperArmLocal));
            Check(Angle(applied, D(raised.UpperArm)) < 1e-5, "rig: the arm goes where asked");
            Check(Angle(D(up.ClavicleLocal), D(identity)) > 0.05, "rig: the clavicle moves");
            var inputs = new RigInput[] { bind, raised, raised };
            var outputs = new RigOutput[3];
            rig.EvaluateBatch(inputs, outputs);
            Check(outputs[1].ClavicleLocal.Equals(up.ClavicleLocal), "rig batch equals single");
            var spanOut = new RigOutput[3];
            rig.EvaluateBatch(new ReadOnlySpan<RigInput>(inputs), new Span<RigOutput>(spanOut));
            Check(spanOut[2].UpperArmLocal.Equals(up.UpperArmLocal), "rig span batch");
            checks++;
            try { rig.Evaluate(new RigInput { Thorax = identity, UpperArm = identity, ClavicleLocal = identity, Weight = 3 }); failures++; }
            catch (ShoulderIkException e) { if (e.Status != Status.OutOfRange || !e.Message.Contains("weight")) { failures++; Console.Error.WriteLine(e.Message); } }
            // The unmanaged pointer (for jobs): the same answers, failures as statuses.
            UnmanagedRig unmanaged = rig.Unmanaged;
            Check(unmanaged.IsCreated && !default(UnmanagedRig).IsCreated, "unmanaged rig: created, default is not");
            RigOutput byPointer;
            Check(unmanaged.TryEvaluate(ref raised, out byPointer) == Status.Ok
                  && byPointer.ClavicleLocal.Equals(up.ClavicleLocal) && byPointer.UpperArmLocal.Equals(up.UpperArmLocal),
                  "unmanaged rig: the rig's answer");
            var badWeight = new RigInput { Thorax = identity, UpperArm = identity, ClavicleLocal = identity, Weight = 3 };
            RigOutput untouched = up;
            Check(unmanaged.TryEvaluate(ref badWeight, out untouched) == Status.OutOfRange
                  && UnmanagedRig.LastError().Contains("weight") && untouched.ClavicleLocal.Equals(up.ClavicleLocal),
                  "unmanaged rig: a refused input is a status, its message kept, the output untouched");
            RigOutput none;
            Check(default(UnmanagedRig).TryEvaluate(ref raised, out none) == Status.NullArgument, "unmanaged rig: default is NullArgument");
            checks++;
            desc.Flags = 4;
            try { using (var s2 = new Solver()) new Rig(s2, desc); failures++; }
            catch (ShoulderIkException e) { if (e.Status != Status.InvalidRig || !e.Message.Contains("flags")) { failures++; Console.Error.WriteLine(e.Message); } }
            rig.Dispose();
        }

        // Dispose twice is harmless; a disposed solver refuses calls.
        var disposed = new Solver();
        disposed.Dispose();
        disposed.Dispose();
        checks++;
        try { disposed.Evaluate(60f, 20f); failures++; Console.Error.WriteLine("a disposed solver evaluated"); }
        catch (ObjectDisposedException) { }

        Console.WriteLine("csharp: " + checks + " checks, " + failures + " failed");
        return failures == 0 ? 0 : 1;
    }
}
