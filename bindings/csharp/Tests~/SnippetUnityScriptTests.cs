// SPDX-License-Identifier: MIT OR Apache-2.0
// The package README's script (the block below "<!-- snippet: unity_script
// -->", MyRightShoulder, compiled from the README at configure time) on a
// stand-in character, beside a twin wearing the component with its right
// side only: the two move the bones alike over the clip, and the script's
// clavicle moves. Not a test inside the editor.
using System;
using ShoulderIk;
using UnityEngine;
using static Checks;

static class SnippetUnityScriptTests
{
    static int Main()
    {
        var scripted = new Humanoid(false);
        var script = scripted.Root.AddComponent<MyRightShoulder>();
        script.chest = scripted.UpperChest;
        script.clavicle = scripted.Clavicle[0];
        script.upperArm = scripted.UpperArm[0];
        script.forearm = scripted.Forearm[0];
        Call(script, "Start");

        var twin = new Humanoid(false);
        var component = twin.Root.AddComponent<ShoulderIkShoulders>();
        component.leftSide = false;
        component.rightClavicle = twin.Clavicle[0];
        component.rightUpperArm = twin.UpperArm[0];
        component.rightForearm = twin.Forearm[0];
        Call(component, "OnEnable");

        Quaternion bindClavicle = scripted.Clavicle[0].rotation;
        double moved = 0;
        double worst = TestHumanoid.WorstOverClip(
            scripted, () => { Call(script, "LateUpdate"); moved = Math.Max(moved, TestHumanoid.Rad(scripted.Clavicle[0].rotation, bindClavicle)); },
            twin, () => Call(component, "LateUpdate"));
        Check(worst < 1e-6, "the README's script moves the bones as the component does (" + worst + " rad apart)");
        Check(moved > 0.1, "the script's clavicle moves over the clip (" + moved + " rad at most)");
        Call(script, "OnDestroy");
        Console.WriteLine("unity script snippet: " + Count + " checks, " + Failures + " failed");
        return Failures == 0 ? 0 : 1;
    }
}
