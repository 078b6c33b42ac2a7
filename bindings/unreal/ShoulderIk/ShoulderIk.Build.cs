// SPDX-License-Identifier: MIT OR Apache-2.0
// Unreal Build Tool rules for the shoulder-ik module: a small UE-style
// wrapper (FShoulderIkSolver) over the prebuilt C library.
//
// Put this folder under <Project or Plugin>/Source/ShoulderIk/, and the
// library under ThirdParty/shoulder_ik/ next to it:
//   ThirdParty/shoulder_ik/include/shoulder_ik.h
//   ThirdParty/shoulder_ik/lib/Linux/libshoulder_ik.so   (or Win64/shoulder_ik.dll + .dll.lib, Mac/libshoulder_ik.dylib)
using System.IO;
using UnrealBuildTool;

public class ShoulderIk : ModuleRules
{
    public ShoulderIk(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
        PublicDependencyModuleNames.AddRange(new string[] { "Core" });

        string ThirdParty = Path.Combine(ModuleDirectory, "..", "ThirdParty", "shoulder_ik");
        PublicIncludePaths.Add(Path.Combine(ThirdParty, "include"));

        if (Target.Platform == UnrealTargetPlatform.Linux)
        {
            string Library = Path.Combine(ThirdParty, "lib", "Linux", "libshoulder_ik.so");
            PublicAdditionalLibraries.Add(Library);
            RuntimeDependencies.Add("$(BinaryOutputDir)/libshoulder_ik.so", Library);
        }
        else if (Target.Platform == UnrealTargetPlatform.Win64)
        {
            PublicAdditionalLibraries.Add(Path.Combine(ThirdParty, "lib", "Win64", "shoulder_ik.dll.lib"));
            PublicDelayLoadDLLs.Add("shoulder_ik.dll");
            RuntimeDependencies.Add("$(BinaryOutputDir)/shoulder_ik.dll", Path.Combine(ThirdParty, "lib", "Win64", "shoulder_ik.dll"));
        }
        else if (Target.Platform == UnrealTargetPlatform.Mac)
        {
            string Library = Path.Combine(ThirdParty, "lib", "Mac", "libshoulder_ik.dylib");
            PublicAdditionalLibraries.Add(Library);
            RuntimeDependencies.Add("$(BinaryOutputDir)/libshoulder_ik.dylib", Library);
        }
    }
}
