// SPDX-License-Identifier: MIT OR Apache-2.0
// The editor module: the Shoulder IK node in the AnimGraph.
using UnrealBuildTool;

public class ShoulderIkEditor : ModuleRules
{
    public ShoulderIkEditor(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
        PublicDependencyModuleNames.AddRange(new string[] { "Core", "CoreUObject", "Engine", "AnimGraph", "AnimGraphRuntime", "BlueprintGraph", "ShoulderIk" });
    }
}
