// SPDX-License-Identifier: MIT OR Apache-2.0
// Unreal Build Tool rules for the ShoulderIk runtime module: FShoulderIkSolver,
// FAnimNode_ShoulderIk and the module that loads the library, over the
// prebuilt C library staged under Source/ThirdParty/shoulder_ik/ by
// .ci/build-platforms.sh (build/dist/unreal/ShoulderIk/):
//   include/shoulder_ik.h
//   lib/Win64/shoulder_ik.dll, shoulder_ik.lib   (MSVC-style import library)
//   lib/Linux/libshoulder_ik.so.0.2              (named by its SONAME)
//   lib/LinuxArm64/libshoulder_ik.so.0.2
using System.IO;
using UnrealBuildTool;

public class ShoulderIk : ModuleRules
{
    /// <summary>The name the Linux loader looks for: the library's SONAME.</summary>
    public const string LinuxSoname = "libshoulder_ik.so.0.2";

    public ShoulderIk(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
        PublicDependencyModuleNames.AddRange(new string[] { "Core", "CoreUObject", "Engine", "AnimGraphRuntime" });
        PrivateDependencyModuleNames.AddRange(new string[] { "Projects" });

        string ThirdParty = Path.Combine(ModuleDirectory, "..", "ThirdParty", "shoulder_ik");
        PublicIncludePaths.Add(Path.Combine(ThirdParty, "include"));

        if (Target.Platform == UnrealTargetPlatform.Win64)
        {
            string Folder = Path.Combine(ThirdParty, "lib", "Win64");
            PublicAdditionalLibraries.Add(Path.Combine(Folder, "shoulder_ik.lib"));
            // Loaded by FShoulderIkModule::StartupModule from the plugin's
            // binaries; delay-loaded so that the editor starts without it on PATH.
            PublicDelayLoadDLLs.Add("shoulder_ik.dll");
            RuntimeDependencies.Add("$(BinaryOutputDir)/shoulder_ik.dll", Path.Combine(Folder, "shoulder_ik.dll"));
        }
        else if (Target.Platform == UnrealTargetPlatform.Linux || Target.Platform == UnrealTargetPlatform.LinuxArm64)
        {
            string Folder = Path.Combine(ThirdParty, "lib", Target.Platform == UnrealTargetPlatform.Linux ? "Linux" : "LinuxArm64");
            string Library = Path.Combine(Folder, LinuxSoname);
            PublicAdditionalLibraries.Add(Library);
            // The executable records the SONAME; a packaged game must carry
            // the file under that name next to its binaries.
            RuntimeDependencies.Add("$(BinaryOutputDir)/" + LinuxSoname, Library);
        }
    }
}
