// SPDX-License-Identifier: MIT OR Apache-2.0
// The conformance vectors (conformance/README.md) through the C# bindings, on
// Mono: every case's status and outputs, as the C harness checks them.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using ShoulderIk;

static class ConformanceRunner
{
    static float ParseFloat(string s)
    {
        switch (s)
        {
            case "nan": return float.NaN;
            case "inf": return float.PositiveInfinity;
            case "-inf": return float.NegativeInfinity;
            default: return float.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture);
        }
    }

    /// <summary>Radians between two rotations (x, y, z, w), q and -q alike.</summary>
    static double Rotation(double[] a, int at, float[] b, int bt)
    {
        double na = 0, nb = 0, dot = 0;
        for (int k = 0; k < 4; k++) { na += a[at + k] * a[at + k]; nb += (double)b[bt + k] * b[bt + k]; dot += a[at + k] * b[bt + k]; }
        double cos = Math.Min(1.0, Math.Abs(dot) / Math.Sqrt(na * nb));
        // sin of the half angle from the chord, for precision near zero
        double half = Math.Sqrt(Math.Max(0.0, 1.0 - cos * cos));
        return 2.0 * Math.Atan2(half, cos);
    }

    static Quat Q(float[] v, int at) { return new Quat(v[at], v[at + 1], v[at + 2], v[at + 3]); }
    static Vec3 V(float[] v, int at) { return new Vec3(v[at], v[at + 1], v[at + 2]); }
    static Bone B(float[] v, int at) { return new Bone(Q(v, at), V(v, at + 4)); }
    static float[] Floats(params Quat[] qs)
    {
        var o = new List<float>();
        foreach (var q in qs) { o.Add(q.X); o.Add(q.Y); o.Add(q.Z); o.Add(q.W); }
        return o.ToArray();
    }

    static int Main(string[] args)
    {
        var solvers = new Dictionary<string, Solver>();
        long cases = 0, failed = 0;
        var worst = new Dictionary<string, double>();
        bool header = false;
        int lineNumber = 0;
        foreach (string raw in File.ReadLines(args[0]))
        {
            lineNumber++;
            if (raw.Length == 0 || raw[0] == '#') continue;
            if (!header) { header = raw == "shoulder-ik-conformance,1"; if (!header) { Console.Error.WriteLine("not a version 1 file"); return 2; } continue; }
            string[] f = raw.Split(',');
            string call = f[0];
            int nIn = int.Parse(f[4], CultureInfo.InvariantCulture);
            var input = new float[nIn];
            for (int k = 0; k < nIn; k++) input[k] = ParseFloat(f[5 + k]);
            int status = int.Parse(f[5 + nIn], CultureInfo.InvariantCulture);
            int nOut = int.Parse(f[6 + nIn], CultureInfo.InvariantCulture);
            var expected = new double[nOut];
            for (int k = 0; k < nOut; k++) expected[k] = double.Parse(f[7 + nIn + k], CultureInfo.InvariantCulture);
            double tolerance = double.Parse(f[7 + nIn + nOut], CultureInfo.InvariantCulture);
            string key = f[1] + "," + f[2] + "," + f[3];
            Solver solver;
            if (!solvers.TryGetValue(key, out solver))
            {
                Options options = Options.Default;
                options.Interpolation = (Interpolation)uint.Parse(f[1]);
                options.Side = (Side)uint.Parse(f[2]);
                options.OutOfRange = (OutOfRange)uint.Parse(f[3]);
                solver = new Solver(options);
                solvers[key] = solver;
            }
            cases++;
            int got = 0;
            float[] output = null;
            try
            {
                switch (call)
                {
                    case "evaluate": { var p = solver.Evaluate(input[0], input[1]); output = Floats(p.Sc, p.Ac, p.Gh); break; }
                    case "evaluate_arm": { var p = solver.EvaluateArm(Q(input, 0)); output = Floats(p.Sc, p.Ac, p.Gh); break; }
                    case "evaluate_direction": { var p = solver.EvaluateDirection(V(input, 0)); output = Floats(p.Sc, p.Ac, p.Gh); break; }
                    case "joint_angles":
                    {
                        var a = solver.JointAngles(new ShoulderPose { Sc = Q(input, 0), Ac = Q(input, 4), Gh = Q(input, 8) });
                        output = new[] { a.Sc0, a.Sc1, a.Sc2, a.Ac0, a.Ac1, a.Ac2, a.Gh0, a.Gh1, a.Gh2 };
                        break;
                    }
                    case "axes_convert_quat": output = Floats(Axes.Convert(Q(input, 2), (AxesKind)(uint)input[0], (AxesKind)(uint)input[1])); break;
                    case "axes_convert_vec3":
                    {
                        var v = Axes.Convert(V(input, 2), (AxesKind)(uint)input[0], (AxesKind)(uint)input[1]);
                        output = new[] { v.X, v.Y, v.Z };
                        break;
                    }
                    case "rig_evaluate":
                    {
                        RigDesc desc = RigDesc.Default;
                        desc.Axes = (AxesKind)(uint)input[0];
                        desc.Flags = (uint)input[1];
                        desc.Up = V(input, 2);
                        desc.Forward = V(input, 5);
                        desc.Thorax = B(input, 8);
                        desc.Clavicle = B(input, 15);
                        desc.Scapula = B(input, 22);
                        desc.UpperArm = B(input, 29);
                        desc.Elbow = V(input, 36);
                        using (var rig = new Rig(solver, desc))
                        {
                            var o = rig.Evaluate(new RigInput { Thorax = Q(input, 39), UpperArm = Q(input, 43), ClavicleLocal = Q(input, 47), Weight = input[51] });
                            output = Floats(o.ClavicleLocal, o.ScapulaLocal, o.UpperArmLocal);
                        }
                        break;
                    }
                    default: Console.Error.WriteLine("line " + lineNumber + ": unknown call " + call); failed++; continue;
                }
            }
            catch (ShoulderIkException e) { got = (int)e.Status; }
            bool ok = got == status;
            if (ok && got == 0)
            {
                double error = 0;
                for (int k = 0; k < nOut; k += call == "joint_angles" || call == "axes_convert_vec3" ? 1 : 4)
                {
                    double e;
                    if (call == "joint_angles") { e = Math.Abs(output[k] - expected[k]) % 360.0; if (e > 180) e = 360 - e; }
                    else if (call == "axes_convert_vec3") e = Math.Abs(output[k] - expected[k]);
                    else e = Rotation(expected, k, output, k);
                    if (!(e <= error)) error = e;
                }
                ok = error <= tolerance;
                double ratio = error / tolerance;
                double previous;
                if (!worst.TryGetValue(call, out previous) || ratio > previous) worst[call] = ratio;
            }
            if (!ok && failed++ < 10) Console.Error.WriteLine("line " + lineNumber + " FAILED (status " + got + "): " + raw);
        }
        foreach (var solver in solvers.Values) solver.Dispose();
        foreach (var pair in worst) Console.WriteLine("  " + pair.Key + ": worst " + (100 * pair.Value).ToString("F1", CultureInfo.InvariantCulture) + "% of its tolerance");
        Console.WriteLine("csharp conformance: " + cases + " cases, " + failed + " failed");
        return failed == 0 && cases > 0 ? 0 : 1;
    }
}
