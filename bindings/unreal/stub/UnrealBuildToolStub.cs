// SPDX-License-Identifier: MIT OR Apache-2.0
// A stand-in for the few Unreal Build Tool types ShoulderIk.Build.cs uses, so
// that mcs compiles the rules here and a small driver runs them for each
// platform (the rules' libraries and runtime dependencies are checked against
// the staged plugin). Not UBT: just its names.
using System;
using System.Collections.Generic;
using System.IO;

namespace UnrealBuildTool
{
    public struct UnrealTargetPlatform
    {
        readonly string name;
        UnrealTargetPlatform(string name) { this.name = name; }
        public static readonly UnrealTargetPlatform Linux = new UnrealTargetPlatform("Linux");
        public static readonly UnrealTargetPlatform LinuxArm64 = new UnrealTargetPlatform("LinuxArm64");
        public static readonly UnrealTargetPlatform Win64 = new UnrealTargetPlatform("Win64");
        public static readonly UnrealTargetPlatform Mac = new UnrealTargetPlatform("Mac");
        public static bool operator ==(UnrealTargetPlatform a, UnrealTargetPlatform b) { return a.name == b.name; }
        public static bool operator !=(UnrealTargetPlatform a, UnrealTargetPlatform b) { return a.name != b.name; }
        public override bool Equals(object o) { return o is UnrealTargetPlatform && ((UnrealTargetPlatform)o).name == name; }
        public override int GetHashCode() { return name.GetHashCode(); }
        public override string ToString() { return name; }
    }

    public class ReadOnlyTargetRules
    {
        public UnrealTargetPlatform Platform;
    }

    public class RuntimeDependencyList : List<KeyValuePair<string, string>>
    {
        public void Add(string destination, string source) { Add(new KeyValuePair<string, string>(destination, source)); }
    }

    public class ModuleRules
    {
        public enum PCHUsageMode { UseExplicitOrSharedPCHs }
        public PCHUsageMode PCHUsage;
        /// <summary>Set by the driver before the rules run (UBT sets it from the file's folder).</summary>
        public static string NextModuleDirectory = ".";
        public string ModuleDirectory = NextModuleDirectory;
        public List<string> PublicDependencyModuleNames = new List<string>();
        public List<string> PrivateDependencyModuleNames = new List<string>();
        public List<string> PublicIncludePaths = new List<string>();
        public List<string> PublicAdditionalLibraries = new List<string>();
        public List<string> PublicDelayLoadDLLs = new List<string>();
        public RuntimeDependencyList RuntimeDependencies = new RuntimeDependencyList();
        public ModuleRules(ReadOnlyTargetRules Target) { }
    }

    /// <summary>Runs the rules for Win64, Linux and LinuxArm64 against a staged plugin.</summary>
    public static class RulesDriver
    {
        public static int Main(string[] args)
        {
            // args[0]: the staged plugin's Source/ShoulderIk folder.
            int failed = 0, checks = 0;
            Action<bool, string> check = (ok, what) => { checks++; if (!ok) { failed++; Console.WriteLine("FAILED: " + what); } };
            foreach (var platform in new[] { UnrealTargetPlatform.Win64, UnrealTargetPlatform.Linux, UnrealTargetPlatform.LinuxArm64 })
            {
                ModuleRules.NextModuleDirectory = args[0];
                var rules = new global::ShoulderIk(new ReadOnlyTargetRules { Platform = platform });
                check(rules.PublicIncludePaths.Count == 1 && File.Exists(Path.Combine(rules.PublicIncludePaths[0], "shoulder_ik.h")),
                      platform + ": the include path holds shoulder_ik.h");
                check(rules.PublicAdditionalLibraries.Count == 1 && File.Exists(rules.PublicAdditionalLibraries[0]),
                      platform + ": the library to link is staged (" + string.Join(", ", rules.PublicAdditionalLibraries) + ")");
                check(rules.RuntimeDependencies.Count == 1, platform + ": one runtime dependency");
                foreach (var dependency in rules.RuntimeDependencies)
                {
                    check(File.Exists(dependency.Value), platform + ": runtime dependency staged: " + dependency.Value);
                    string name = Path.GetFileName(dependency.Key);
                    string expected = platform == UnrealTargetPlatform.Win64 ? "shoulder_ik.dll" : global::ShoulderIk.LinuxSoname;
                    check(name == expected && Path.GetFileName(dependency.Value) == expected,
                          platform + ": staged as " + expected + " (" + dependency.Key + ")");
                }
                check((platform == UnrealTargetPlatform.Win64) == rules.PublicDelayLoadDLLs.Contains("shoulder_ik.dll"),
                      platform + ": delay-load only on Windows");
            }
            Console.WriteLine("unreal build rules: " + checks + " checks, " + failed + " failed");
            return failed == 0 ? 0 : 1;
        }
    }
}
