/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// FAnimNode_ShoulderIk: natural shoulders in the AnimGraph. From each upper
// arm's animated rotation it takes the clavicle that measured shoulders show
// for that arm (shoulder-ik's rig mode) and writes the clavicle and the upper
// arm in component space; the upper arm keeps exactly its animated
// orientation. The reference pose is the skeleton's ref pose. Add it after
// the animation and before hand IK (the shoulder moves with the clavicle).
#pragma once

#include "CoreMinimal.h"
#include "BoneControllers/AnimNode_SkeletalControlBase.h"
#include "AnimNode_ShoulderIk.generated.h"

struct SikRig;

/** How the measured table is interpolated (the C API's SIK_INTERPOLATION_*). */
UENUM(BlueprintType)
enum class EShoulderIkInterpolation : uint8
{
    SeedSquad = 0,
    Slerp = 1,
    C1Squad = 2,
};

/** The rigs of both sides, shared by the copies the engine makes of a node, and the chest they hang from. */
struct SHOULDERIK_API FShoulderIkRigs
{
    SikRig* Rig[2] = {nullptr, nullptr};
    /** The chest's compact pose index (the Chest bone, or the clavicles' parent); -1 for none. */
    int32 Chest = -1;
    FShoulderIkRigs() = default;
    FShoulderIkRigs(const FShoulderIkRigs&) = delete;
    FShoulderIkRigs& operator=(const FShoulderIkRigs&) = delete;
    ~FShoulderIkRigs();
};

USTRUCT(BlueprintInternalUseOnly)
struct SHOULDERIK_API FAnimNode_ShoulderIk : public FAnimNode_SkeletalControlBase
{
    GENERATED_BODY()

    /**
     * The bone both clavicles hang from (spine_05 on the UE5 mannequin,
     * spine_03 on UE4's). Empty: the right clavicle's parent (else the left's).
     */
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference Chest;
    /** The arms' bones; the defaults are the UE4 and UE5 mannequins' names. */
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference RightClavicle = FBoneReference(FName(TEXT("clavicle_r")));
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference RightUpperArm = FBoneReference(FName(TEXT("upperarm_r")));
    /** The right forearm: its origin is the elbow. */
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference RightLowerArm = FBoneReference(FName(TEXT("lowerarm_r")));
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference LeftClavicle = FBoneReference(FName(TEXT("clavicle_l")));
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference LeftUpperArm = FBoneReference(FName(TEXT("upperarm_l")));
    UPROPERTY(EditAnywhere, Category = "Bones")
    FBoneReference LeftLowerArm = FBoneReference(FName(TEXT("lowerarm_l")));

    /** 0: the animation's right clavicle, 1: the data's, between: a blend. */
    UPROPERTY(EditAnywhere, BlueprintReadWrite, Category = "Settings", meta = (PinShownByDefault, ClampMin = "0.0", ClampMax = "1.0"))
    float RightAlpha = 1.0f;
    /** 0: the animation's left clavicle, 1: the data's, between: a blend. */
    UPROPERTY(EditAnywhere, BlueprintReadWrite, Category = "Settings", meta = (PinShownByDefault, ClampMin = "0.0", ClampMax = "1.0"))
    float LeftAlpha = 1.0f;
    UPROPERTY(EditAnywhere, Category = "Settings")
    EShoulderIkInterpolation Interpolation = EShoulderIkInterpolation::SeedSquad;
    /** The way the character faces in component space (the UE mannequin: +Y). */
    UPROPERTY(EditAnywhere, Category = "Settings")
    FVector CharacterForward = FVector(0.0, 1.0, 0.0);
    /** Up in component space. */
    UPROPERTY(EditAnywhere, Category = "Settings")
    FVector CharacterUp = FVector(0.0, 0.0, 1.0);

    // FAnimNode_SkeletalControlBase
    virtual void EvaluateSkeletalControl_AnyThread(FComponentSpacePoseContext& Output, TArray<FBoneTransform>& OutBoneTransforms) override;
    virtual bool IsValidToEvaluate(const USkeleton* Skeleton, const FBoneContainer& RequiredBones) override;

    /** Whether the rig of a side (0 right, 1 left) was built from the reference pose. */
    bool HasRig(int32 Side) const;

private:
    virtual void InitializeBoneReferences(const FBoneContainer& RequiredBones) override;

    TSharedPtr<FShoulderIkRigs> Rigs;
    /** Per side: whether the last frame was refused and reported (one warning per run of refused frames). */
    bool bFailing[2] = {false, false};
};
