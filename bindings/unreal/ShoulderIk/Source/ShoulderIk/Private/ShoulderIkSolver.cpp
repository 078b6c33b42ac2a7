// SPDX-License-Identifier: MIT OR Apache-2.0
#include "ShoulderIkSolver.h"

#include "shoulder_ik.h"

DEFINE_LOG_CATEGORY_STATIC(LogShoulderIk, Log, All);

namespace
{
SikQuat ToSik(const FQuat& Q)
{
    return SikQuat{static_cast<float>(Q.X), static_cast<float>(Q.Y), static_cast<float>(Q.Z), static_cast<float>(Q.W)};
}

FQuat FromSik(const SikQuat& Q)
{
    return FQuat(Q.x, Q.y, Q.z, Q.w);  // FQuat's constructor is (X, Y, Z, W)
}

/** ISB to Unreal axes; on failure (impossible for finite input) the input is returned. */
FQuat IsbToUnreal(const SikQuat& Q)
{
    SikQuat Out;
    return sik_axes_convert_quat(Q, SIK_AXES_ISB, SIK_AXES_UNREAL, &Out) == SIK_OK ? FromSik(Out) : FromSik(Q);
}
}  // namespace

FShoulderIkSolver::FShoulderIkSolver(bool bLeft)
{
    SikOptions Options = sik_options_default();
    Options.side = bLeft ? SIK_SIDE_LEFT : SIK_SIDE_RIGHT;
    if (sik_solver_new(&Options, &Solver) != SIK_OK)
    {
        UE_LOG(LogShoulderIk, Error, TEXT("shoulder-ik: %s"), *LastError());
        Solver = nullptr;
    }
}

FShoulderIkSolver::~FShoulderIkSolver() { sik_solver_free(Solver); }

FShoulderIkSolver::FShoulderIkSolver(FShoulderIkSolver&& Other) : Solver(Other.Solver) { Other.Solver = nullptr; }

FShoulderIkSolver& FShoulderIkSolver::operator=(FShoulderIkSolver&& Other)
{
    if (this != &Other)
    {
        sik_solver_free(Solver);
        Solver = Other.Solver;
        Other.Solver = nullptr;
    }
    return *this;
}

bool FShoulderIkSolver::Finish(int32 Status, const void* Pose, FShoulderIkPose& OutPose) const
{
    if (Status != SIK_OK)
    {
        UE_LOG(LogShoulderIk, Warning, TEXT("shoulder-ik: %s"), *LastError());
        return false;
    }
    const SikShoulderPose& P = *static_cast<const SikShoulderPose*>(Pose);
    OutPose.Sternoclavicular = IsbToUnreal(P.sc);
    OutPose.Acromioclavicular = IsbToUnreal(P.ac);
    OutPose.Glenohumeral = IsbToUnreal(P.gh);
    return true;
}

bool FShoulderIkSolver::Evaluate(float ElevationDeg, float PlaneDeg, FShoulderIkPose& OutPose) const
{
    SikShoulderPose Pose;
    return Finish(sik_solver_evaluate(Solver, ElevationDeg, PlaneDeg, &Pose), &Pose, OutPose);
}

bool FShoulderIkSolver::EvaluateDirection(const FVector& UpperArmDirection, FShoulderIkPose& OutPose) const
{
    const SikVec3 InUnreal{static_cast<float>(UpperArmDirection.X), static_cast<float>(UpperArmDirection.Y),
                           static_cast<float>(UpperArmDirection.Z)};
    SikVec3 InIsb;
    SikShoulderPose Pose;
    int32 Status = sik_axes_convert_vec3(InUnreal, SIK_AXES_UNREAL, SIK_AXES_ISB, &InIsb);
    if (Status == SIK_OK) Status = sik_solver_evaluate_direction(Solver, InIsb, &Pose);
    return Finish(Status, &Pose, OutPose);
}

bool FShoulderIkSolver::EvaluateArm(const FQuat& HumerusInThorax, FShoulderIkPose& OutPose) const
{
    SikQuat InIsb;
    SikShoulderPose Pose;
    int32 Status = sik_axes_convert_quat(ToSik(HumerusInThorax), SIK_AXES_UNREAL, SIK_AXES_ISB, &InIsb);
    if (Status == SIK_OK) Status = sik_solver_evaluate_arm(Solver, InIsb, &Pose);
    return Finish(Status, &Pose, OutPose);
}

FString FShoulderIkSolver::LastError() { return FString(UTF8_TO_TCHAR(sik_last_error_message())); }
