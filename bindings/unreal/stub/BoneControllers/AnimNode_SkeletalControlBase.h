/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// Stand-ins for the animation types FAnimNode_ShoulderIk uses: a compact pose
// of bones with parents and a reference pose, component-space poses, bone
// references and the skeletal-control node base. Not Unreal's code. Tests only.
#pragma once

#include "CoreMinimal.h"

class USkeleton {};

class FCompactPoseBoneIndex {
public:
    explicit FCompactPoseBoneIndex(int32 InIndex) : Index(InIndex) {}
    int32 GetInt() const { return Index; }
    bool operator<(const FCompactPoseBoneIndex &B) const { return Index < B.Index; }

private:
    int32 Index;
};

/** The bones an evaluation needs: names, parents (-1: none), reference-pose locals. */
class FBoneContainer {
public:
    std::vector<FName> Names;
    std::vector<int32> Parents;
    std::vector<FTransform> RefPose;
    const FTransform &GetRefPoseTransform(const FCompactPoseBoneIndex &Index) const { return RefPose[Index.GetInt()]; }
    FCompactPoseBoneIndex GetParentBoneIndex(const FCompactPoseBoneIndex &Index) const {
        return FCompactPoseBoneIndex(Parents[Index.GetInt()]);
    }
    int32 Find(const FName &Name) const {
        for (size_t i = 0; i < Names.size(); ++i) {
            if (Names[i] == Name) return static_cast<int32>(i);
        }
        return -1;
    }
};

struct FBoneReference {
    FName BoneName;
    int32 CachedIndex = -1;
    FBoneReference() = default;
    FBoneReference(const char *Name) : BoneName(Name) {}
    explicit FBoneReference(const FName &Name) : BoneName(Name) {}
    bool Initialize(const FBoneContainer &Bones) {
        CachedIndex = Bones.Find(BoneName);
        return CachedIndex >= 0;
    }
    bool IsValidToEvaluate(const FBoneContainer &) const { return CachedIndex >= 0; }
    FCompactPoseBoneIndex GetCompactPoseIndex(const FBoneContainer &) const { return FCompactPoseBoneIndex(CachedIndex); }
};

class FCompactPose {
public:
    explicit FCompactPose(const FBoneContainer &InBones) : Bones(&InBones) {}
    const FBoneContainer &GetBoneContainer() const { return *Bones; }

private:
    const FBoneContainer *Bones;
};

/** A pose in component space, computed from locals through the parents. */
template <typename PoseType>
class FCSPose {
public:
    explicit FCSPose(const FBoneContainer &Bones) : Pose(Bones), Transforms(Bones.Names.size()) {}
    const PoseType &GetPose() const { return Pose; }
    const FTransform &GetComponentSpaceTransform(FCompactPoseBoneIndex Index) const { return Transforms[Index.GetInt()]; }
    void SetComponentSpaceTransform(FCompactPoseBoneIndex Index, const FTransform &T) { Transforms[Index.GetInt()] = T; }
    /** From local transforms (the animation's), through the parents. */
    void SetLocals(const std::vector<FTransform> &Locals) {
        const FBoneContainer &Bones = Pose.GetBoneContainer();
        for (size_t i = 0; i < Locals.size(); ++i) {
            const int32 Parent = Bones.Parents[i];
            Transforms[i] = Parent < 0 ? Locals[i] : Locals[i] * Transforms[Parent];
        }
    }

private:
    PoseType Pose;
    std::vector<FTransform> Transforms;
};

struct FComponentSpacePoseContext {
    FCSPose<FCompactPose> Pose;
    explicit FComponentSpacePoseContext(const FBoneContainer &Bones) : Pose(Bones) {}
};

struct FBoneTransform {
    FCompactPoseBoneIndex BoneIndex;
    FTransform Transform;
    FBoneTransform(FCompactPoseBoneIndex InIndex, const FTransform &InTransform) : BoneIndex(InIndex), Transform(InTransform) {}
};

struct FCompareBoneTransformIndex {
    bool operator()(const FBoneTransform &A, const FBoneTransform &B) const { return A.BoneIndex < B.BoneIndex; }
};

struct FAnimNode_SkeletalControlBase {
    virtual ~FAnimNode_SkeletalControlBase() = default;
    virtual void EvaluateSkeletalControl_AnyThread(FComponentSpacePoseContext &, TArray<FBoneTransform> &) {}
    virtual bool IsValidToEvaluate(const USkeleton *, const FBoneContainer &) { return false; }
    /** What the engine calls when the required bones change; public here so that a test can call it. */
    void InitializeBoneReferencesForTest(const FBoneContainer &Bones) { InitializeBoneReferences(Bones); }

private:
    virtual void InitializeBoneReferences(const FBoneContainer &) {}
};
