// SPDX-License-Identifier: MIT OR Apache-2.0
#include "AnimNode_ShoulderIk.h"

#include "ShoulderIkModule.h"

#include "shoulder_ik.h"

DEFINE_LOG_CATEGORY_STATIC(LogShoulderIkNode, Log, All);

namespace
{
SikQuat ToSik(const FQuat& Q)
{
    return SikQuat{static_cast<float>(Q.X), static_cast<float>(Q.Y), static_cast<float>(Q.Z), static_cast<float>(Q.W)};
}

FQuat FromSik(const SikQuat& Q) { return FQuat(Q.x, Q.y, Q.z, Q.w); }

SikVec3 ToSik(const FVector& V)
{
    return SikVec3{static_cast<float>(V.X), static_cast<float>(V.Y), static_cast<float>(V.Z)};
}

/** A bone's reference pose in component space: its ref-pose locals composed up the parents. */
FTransform ComponentSpaceRefPose(const FBoneContainer& Bones, FCompactPoseBoneIndex Index)
{
    FTransform Pose = Bones.GetRefPoseTransform(Index);
    for (FCompactPoseBoneIndex Parent = Bones.GetParentBoneIndex(Index); Parent.GetInt() >= 0;
         Parent = Bones.GetParentBoneIndex(Parent))
    {
        Pose = Pose * Bones.GetRefPoseTransform(Parent);
    }
    return Pose;
}

SikBone BoneOf(const FTransform& Pose) { return SikBone{ToSik(Pose.GetRotation()), ToSik(Pose.GetTranslation())}; }
}  // namespace

FShoulderIkRigs::~FShoulderIkRigs()
{
    // Only rigs the library made: without them it may not be loaded (a
    // delay-loaded DLL that was not found fails on its first call).
    for (SikRig* Built : Rig)
    {
        if (Built != nullptr)
        {
            sik_rig_free(Built);
        }
    }
}

bool FAnimNode_ShoulderIk::HasRig(int32 Side) const
{
    return Rigs.IsValid() && Side >= 0 && Side < 2 && Rigs->Rig[Side] != nullptr;
}

void FAnimNode_ShoulderIk::InitializeBoneReferences(const FBoneContainer& RequiredBones)
{
    FBoneReference* References[] = {&Chest, &RightClavicle, &RightUpperArm, &RightLowerArm, &LeftClavicle, &LeftUpperArm, &LeftLowerArm};
    for (FBoneReference* Reference : References)
    {
        Reference->Initialize(RequiredBones);
    }
    Rigs = MakeShared<FShoulderIkRigs>();
    if (!FShoulderIkModule::IsLibraryReady())
    {
        UE_LOG(LogShoulderIkNode, Warning, TEXT("shoulder-ik: the library is not ready; the node stays inactive"));
        return;
    }
    const FBoneReference* Arms[2][3] = {{&RightClavicle, &RightUpperArm, &RightLowerArm}, {&LeftClavicle, &LeftUpperArm, &LeftLowerArm}};
    if (Chest.IsValidToEvaluate(RequiredBones))
    {
        Rigs->Chest = Chest.GetCompactPoseIndex(RequiredBones).GetInt();
    }
    else if (Chest.BoneName.IsNone())
    {
        // No chest named: the bone the clavicles hang from.
        for (int32 Side = 0; Side < 2 && Rigs->Chest < 0; ++Side)
        {
            if (Arms[Side][0]->IsValidToEvaluate(RequiredBones))
            {
                Rigs->Chest = RequiredBones.GetParentBoneIndex(Arms[Side][0]->GetCompactPoseIndex(RequiredBones)).GetInt();
            }
        }
    }
    if (Rigs->Chest < 0)
    {
        return;
    }
    const FCompactPoseBoneIndex ChestIndex(Rigs->Chest);
    for (int32 Side = 0; Side < 2; ++Side)
    {
        if (!Arms[Side][0]->IsValidToEvaluate(RequiredBones) || !Arms[Side][1]->IsValidToEvaluate(RequiredBones) ||
            !Arms[Side][2]->IsValidToEvaluate(RequiredBones))
        {
            continue;
        }
        SikRigDesc Desc = sik_rig_desc_default();
        Desc.axes = SIK_AXES_UNREAL;
        Desc.up = ToSik(CharacterUp);
        Desc.forward = ToSik(CharacterForward);
        Desc.thorax = BoneOf(ComponentSpaceRefPose(RequiredBones, ChestIndex));
        Desc.clavicle = BoneOf(ComponentSpaceRefPose(RequiredBones, Arms[Side][0]->GetCompactPoseIndex(RequiredBones)));
        Desc.upper_arm = BoneOf(ComponentSpaceRefPose(RequiredBones, Arms[Side][1]->GetCompactPoseIndex(RequiredBones)));
        Desc.elbow = ToSik(ComponentSpaceRefPose(RequiredBones, Arms[Side][2]->GetCompactPoseIndex(RequiredBones)).GetTranslation());
        const SikSolver* Solver =
            FShoulderIkModule::SharedSolver(static_cast<uint32>(Interpolation), Side == 0 ? SIK_SIDE_RIGHT : SIK_SIDE_LEFT);
        if (Solver == nullptr)
        {
            UE_LOG(LogShoulderIkNode, Warning, TEXT("shoulder-ik: %s side: no solver for interpolation %d"),
                   Side == 0 ? TEXT("right") : TEXT("left"), static_cast<int32>(Interpolation));
        }
        else if (sik_rig_new(Solver, &Desc, &Rigs->Rig[Side]) != SIK_OK)
        {
            UE_LOG(LogShoulderIkNode, Warning, TEXT("shoulder-ik: %s side: %s"), Side == 0 ? TEXT("right") : TEXT("left"),
                   UTF8_TO_TCHAR(sik_last_error_message()));
            Rigs->Rig[Side] = nullptr;
        }
    }
}

bool FAnimNode_ShoulderIk::IsValidToEvaluate(const USkeleton* /*Skeleton*/, const FBoneContainer& /*RequiredBones*/)
{
    return Rigs.IsValid() && Rigs->Chest >= 0 && (HasRig(0) || HasRig(1));
}

void FAnimNode_ShoulderIk::EvaluateSkeletalControl_AnyThread(FComponentSpacePoseContext& Output, TArray<FBoneTransform>& OutBoneTransforms)
{
    const FBoneContainer& Bones = Output.Pose.GetPose().GetBoneContainer();
    const FCompactPoseBoneIndex ChestIndex(Rigs->Chest);
    const FQuat ThoraxRotation = Output.Pose.GetComponentSpaceTransform(ChestIndex).GetRotation();
    const FBoneReference* Arms[2][2] = {{&RightClavicle, &RightUpperArm}, {&LeftClavicle, &LeftUpperArm}};
    const float Weights[2] = {RightAlpha, LeftAlpha};
    for (int32 Side = 0; Side < 2; ++Side)
    {
        if (!HasRig(Side) || !(Weights[Side] > 0.0f))
        {
            continue;
        }
        const FCompactPoseBoneIndex ClavicleIndex = Arms[Side][0]->GetCompactPoseIndex(Bones);
        const FCompactPoseBoneIndex UpperArmIndex = Arms[Side][1]->GetCompactPoseIndex(Bones);
        const FTransform Clavicle = Output.Pose.GetComponentSpaceTransform(ClavicleIndex);
        const FTransform UpperArm = Output.Pose.GetComponentSpaceTransform(UpperArmIndex);
        SikRigInput Input;
        Input.thorax = ToSik(ThoraxRotation);
        Input.upper_arm = ToSik(UpperArm.GetRotation());
        Input.clavicle_local = ToSik(ThoraxRotation.Inverse() * Clavicle.GetRotation());
        Input.weight = Weights[Side] < 1.0f ? Weights[Side] : 1.0f;
        SikRigOutput Result;
        if (sik_rig_evaluate(Rigs->Rig[Side], &Input, &Result) != SIK_OK)
        {
            // The bones keep the animation's pose; one warning until a frame succeeds again.
            if (!bFailing[Side])
            {
                UE_LOG(LogShoulderIkNode, Warning, TEXT("shoulder-ik: %s side keeps the animation's pose while its frames are refused: %s"),
                       Side == 0 ? TEXT("right") : TEXT("left"), UTF8_TO_TCHAR(sik_last_error_message()));
            }
            bFailing[Side] = true;
            continue;
        }
        bFailing[Side] = false;
        // The clavicle turns about its own origin (the SC joint); the
        // shoulder moves with it, and the upper arm keeps its orientation.
        const FQuat NewClavicle = ThoraxRotation * FromSik(Result.clavicle_local);
        const FQuat NewUpperArm = NewClavicle * FromSik(Result.upper_arm_local);
        const FVector Offset = Clavicle.GetRotation().Inverse().RotateVector(UpperArm.GetTranslation() - Clavicle.GetTranslation());
        OutBoneTransforms.Add(FBoneTransform(ClavicleIndex, FTransform(NewClavicle, Clavicle.GetTranslation(), Clavicle.GetScale3D())));
        OutBoneTransforms.Add(FBoneTransform(
            UpperArmIndex, FTransform(NewUpperArm, Clavicle.GetTranslation() + NewClavicle.RotateVector(Offset), UpperArm.GetScale3D())));
    }
    OutBoneTransforms.Sort(FCompareBoneTransformIndex());
}
