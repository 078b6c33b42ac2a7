/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// FShoulderIkSolver: the shoulder-ik solver in Unreal's types and axes.
//
// Unreal's axes are x forward, y right, z up (left-handed); the library's are
// ISB: x forward (anterior), y up, z right (right-handed). Every rotation and
// vector crossing this wrapper is converted with sik_axes_convert_* (the math
// is in the library's README, "Engine axes"). Rotations are joint rotations:
// child bone relative to its parent, see docs/rigging.md for bind offsets.
#pragma once

#include "CoreMinimal.h"

struct SikSolver;

/** The three joint rotations, in Unreal axes. */
struct SHOULDERIK_API FShoulderIkPose
{
    FQuat Sternoclavicular;   // clavicle in thorax
    FQuat Acromioclavicular;  // scapula in clavicle
    FQuat Glenohumeral;       // humerus in scapula
};

/** Owns a solver (move-only). Thread-safe to evaluate from any number of threads. */
class SHOULDERIK_API FShoulderIkSolver
{
public:
    /** A right (bLeft = false) or left shoulder on the embedded table; check IsValid(). */
    explicit FShoulderIkSolver(bool bLeft = false);
    ~FShoulderIkSolver();
    FShoulderIkSolver(FShoulderIkSolver&& Other);
    FShoulderIkSolver& operator=(FShoulderIkSolver&& Other);
    FShoulderIkSolver(const FShoulderIkSolver&) = delete;
    FShoulderIkSolver& operator=(const FShoulderIkSolver&) = delete;

    bool IsValid() const { return Solver != nullptr; }

    /** Paper mode: elevation and plane of elevation in degrees. False (and a log line) on failure. */
    bool Evaluate(float ElevationDeg, float PlaneDeg, FShoulderIkPose& OutPose) const;

    /** Arm mode from the upper arm's direction (shoulder to elbow), in the thorax's Unreal axes. */
    bool EvaluateDirection(const FVector& UpperArmDirection, FShoulderIkPose& OutPose) const;

    /** Arm mode from the humerus orientation in the thorax, in Unreal axes. */
    bool EvaluateArm(const FQuat& HumerusInThorax, FShoulderIkPose& OutPose) const;

    /** The library's last error message on this thread. */
    static FString LastError();

private:
    bool Finish(int32 Status, const void* Pose, FShoulderIkPose& OutPose) const;
    SikSolver* Solver = nullptr;
};
