// SPDX-License-Identifier: MIT OR Apache-2.0
// FAnimNode_ShoulderIk on a stand-in mannequin-like skeleton (component space
// z up, facing +y, the character's right at -x, centimetres; every bone with
// its own axes, x along the bone as in Unreal), driven through a clip as the
// AnimGraph would: the animation's component-space pose in, the node's bone
// transforms out. Also the module's startup and the editor node. Not compiled
// against a real engine.
#include <cmath>
#include <cstdio>
#include <vector>

#include "AnimGraphNode_ShoulderIk.h"
#include "AnimNode_ShoulderIk.h"
#include "ShoulderIkModule.h"
#include "shoulder_ik.h"

IModuleInterface *CreateModule_ShoulderIk();
IModuleInterface *CreateModule_ShoulderIkEditor();

static int checks = 0, failures = 0;
#define CHECK(c)                                                                       \
    do {                                                                               \
        ++checks;                                                                      \
        if (!(c)) {                                                                    \
            ++failures;                                                                \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #c); \
        }                                                                              \
    } while (0)

namespace {
const double Pi = 3.14159265358979323846;

double Length(const FVector &V) { return std::sqrt(V.X * V.X + V.Y * V.Y + V.Z * V.Z); }
FVector Normal(const FVector &V) { return V * (1.0 / Length(V)); }
double Dot(const FVector &A, const FVector &B) { return A.X * B.X + A.Y * B.Y + A.Z * B.Z; }
FVector Cross(const FVector &A, const FVector &B) {
    return FVector(A.Y * B.Z - A.Z * B.Y, A.Z * B.X - A.X * B.Z, A.X * B.Y - A.Y * B.X);
}
double Angle(const FVector &A, const FVector &B) { return std::atan2(Length(Cross(A, B)), Dot(A, B)); }
FQuat AxisAngle(const FVector &Axis, double Degrees) {
    const FVector N = Normal(Axis);
    const double Half = Degrees * Pi / 360.0;
    return FQuat(N.X * std::sin(Half), N.Y * std::sin(Half), N.Z * std::sin(Half), std::cos(Half));
}
FQuat FromTo(const FVector &From, const FVector &To) {
    const FVector A = Normal(From), B = Normal(To), C = Cross(A, B);
    const FQuat Q(C.X, C.Y, C.Z, 1.0 + Dot(A, B));
    const double N = std::sqrt(Q.X * Q.X + Q.Y * Q.Y + Q.Z * Q.Z + Q.W * Q.W);
    return FQuat(Q.X / N, Q.Y / N, Q.Z / N, Q.W / N);
}
/** Radians between two rotations. */
double Angle(const FQuat &A, const FQuat &B) {
    const FQuat R = A.Inverse() * B;
    return 2.0 * std::atan2(std::sqrt(R.X * R.X + R.Y * R.Y + R.Z * R.Z), std::fabs(R.W));
}

enum Bone { Root, Pelvis, Spine01, Spine03, ClavicleR, UpperArmR, LowerArmR, ClavicleL, UpperArmL, LowerArmL, Count };
const Bone Clavicles[2] = {ClavicleR, ClavicleL}, UpperArms[2] = {UpperArmR, UpperArmL}, LowerArms[2] = {LowerArmR, LowerArmL};

struct Mannequin {
    FBoneContainer Bones;
    std::vector<FTransform> RefComponent;  // reference pose, component space

    Mannequin() {
        const char *Names[Count] = {"root", "pelvis", "spine_01", "spine_03", "clavicle_r", "upperarm_r",
                                    "lowerarm_r", "clavicle_l", "upperarm_l", "lowerarm_l"};
        const int32 Parents[Count] = {-1, Root, Pelvis, Spine01, Spine03, ClavicleR, UpperArmR, Spine03, ClavicleL, UpperArmL};
        const FVector Positions[Count] = {{0, 0, 0},    {0, 0, 95},    {0, 2, 105},  {0, 2, 130},  {-3, 4, 148},
                                          {-18, 0, 147}, {-46, -1, 147}, {3, 4, 148}, {18, 0, 147}, {46, -1, 147}};
        const FQuat Axes[Count] = {FQuat::Identity,
                                   AxisAngle(FVector(0, 1, 0), -90),
                                   AxisAngle(FVector(1, 0.2, 0), -85),
                                   AxisAngle(FVector(1, 0, 0.3), -95),
                                   AxisAngle(FVector(0.3, 1, 0.2), 100),
                                   AxisAngle(FVector(0.1, 0.2, 1), 175),
                                   AxisAngle(FVector(0.2, 0.1, 1), 170),
                                   AxisAngle(FVector(0.3, 1, -0.2), -80),
                                   AxisAngle(FVector(-0.1, 0.2, 1), 5),
                                   AxisAngle(FVector(0.2, -0.1, 1), 10)};
        for (int i = 0; i < Count; ++i) {
            Bones.Names.push_back(FName(Names[i]));
            Bones.Parents.push_back(Parents[i]);
            RefComponent.push_back(FTransform(Axes[i], Positions[i]));
        }
        for (int i = 0; i < Count; ++i) {
            const int32 P = Parents[i];
            if (P < 0) {
                Bones.RefPose.push_back(RefComponent[i]);
            } else {
                const FQuat PR = RefComponent[P].GetRotation();
                Bones.RefPose.push_back(FTransform(PR.Inverse() * RefComponent[i].GetRotation(),
                                                   PR.Inverse().RotateVector(RefComponent[i].GetTranslation() -
                                                                             RefComponent[P].GetTranslation())));
            }
        }
    }

    /** The character's right (-x), forward (+y), up (+z): an arm direction of elevation and plane. */
    static FVector Direction(double ElevationDeg, double PlaneDeg, int Side) {
        const double E = ElevationDeg * Pi / 180, P = PlaneDeg * Pi / 180;
        const double Lateral = std::sin(E) * std::cos(P);
        return FVector(Side == 0 ? -Lateral : Lateral, std::sin(E) * std::sin(P), -std::cos(E));
    }

    /**
     * The animation's pose: a chest sway, the clavicles at their reference,
     * each upper arm turned from its reference direction to the wanted one
     * (relative to the swayed chest). Also returns the chest's turn.
     */
    std::vector<FTransform> Locals(double ElevationDeg, double PlaneDeg, double SwayDeg, FQuat &ChestTurn) const {
        std::vector<FTransform> Locals = Bones.RefPose;
        Locals[Spine01].SetRotation(Bones.RefPose[Spine01].GetRotation() * AxisAngle(FVector(0.2, 1, 0.3), SwayDeg));
        FCSPose<FCompactPose> Pose(Bones);
        Pose.SetLocals(Locals);
        ChestTurn = Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(Spine03)).GetRotation() *
                    RefComponent[Spine03].GetRotation().Inverse();
        for (int Side = 0; Side < 2; ++Side) {
            const FVector Reference = RefComponent[LowerArms[Side]].GetTranslation() - RefComponent[UpperArms[Side]].GetTranslation();
            const FQuat Wanted = ChestTurn * FromTo(Reference, Direction(ElevationDeg, PlaneDeg, Side)) *
                                 RefComponent[UpperArms[Side]].GetRotation();
            const FQuat Clavicle = Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(Clavicles[Side])).GetRotation();
            Locals[UpperArms[Side]].SetRotation(Clavicle.Inverse() * Wanted);
        }
        return Locals;
    }
};

/** Applies a node's outputs to a component-space pose. */
void Apply(FCSPose<FCompactPose> &Pose, TArray<FBoneTransform> &Out) {
    for (FBoneTransform &T : Out) Pose.SetComponentSpaceTransform(T.BoneIndex, T.Transform);
}

FAnimNode_ShoulderIk MakeNode() {
    FAnimNode_ShoulderIk Node;
    Node.Chest = FBoneReference("spine_03");
    Node.RightClavicle = FBoneReference("clavicle_r");
    Node.RightUpperArm = FBoneReference("upperarm_r");
    Node.RightLowerArm = FBoneReference("lowerarm_r");
    Node.LeftClavicle = FBoneReference("clavicle_l");
    Node.LeftUpperArm = FBoneReference("upperarm_l");
    Node.LeftLowerArm = FBoneReference("lowerarm_l");
    return Node;
}
}  // namespace

int main() {
    IModuleInterface *Module = CreateModule_ShoulderIk();
    Module->StartupModule();
    CHECK(FShoulderIkModule::IsLibraryReady());

    // One solver per interpolation and side for every node.
    const SikSolver *Shared = FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT);
    CHECK(Shared != nullptr && FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT) == Shared);
    CHECK(FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_LEFT) != Shared);
    CHECK(FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SLERP, SIK_SIDE_RIGHT) != Shared);
    CHECK(FShoulderIkModule::SharedSolver(3, SIK_SIDE_RIGHT) == nullptr && FShoulderIkModule::SharedSolver(0, 2) == nullptr);

    const Mannequin Body;
    FAnimNode_ShoulderIk Node = MakeNode();
    Node.InitializeBoneReferencesForTest(Body.Bones);
    CHECK(Node.HasRig(0) && Node.HasRig(1));
    // Bones initialised again (as a LOD change does): new rigs on the same solvers.
    Node.InitializeBoneReferencesForTest(Body.Bones);
    CHECK(Node.HasRig(0) && Node.HasRig(1));
    CHECK(FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT) == Shared);
    CHECK(Node.IsValidToEvaluate(nullptr, Body.Bones));
    FAnimNode_ShoulderIk Copy = Node;  // the engine copies nodes: the rigs are shared, freed once
    CHECK(Copy.HasRig(0));

    // The reference pose replays.
    {
        FComponentSpacePoseContext Context(Body.Bones);
        Context.Pose.SetLocals(Body.Bones.RefPose);
        TArray<FBoneTransform> Out;
        Node.EvaluateSkeletalControl_AnyThread(Context, Out);
        CHECK(Out.Num() == 4);
        for (int32 i = 1; i < Out.Num(); ++i) CHECK(Out[i - 1].BoneIndex < Out[i].BoneIndex);
        for (FBoneTransform &T : Out) {
            const FTransform &Reference = Body.RefComponent[T.BoneIndex.GetInt()];
            CHECK(Angle(T.Transform.GetRotation(), Reference.GetRotation()) < 1e-4);
            CHECK(Length(T.Transform.GetTranslation() - Reference.GetTranslation()) < 1e-3);
        }
    }

    // A clip: frontal raise from arm down to overhead, forward raise, a walk swing.
    struct Frame { double Elevation, Plane, Sway; bool Continues; };
    std::vector<Frame> Clip;
    for (int i = 0; i <= 120; ++i) Clip.push_back({2 + 173.0 * i / 120, 0, 4 * std::sin(i * 0.1), i > 0});
    for (int i = 0; i <= 120; ++i) Clip.push_back({175 - 170.0 * i / 120, 90, 3 * std::cos(i * 0.07), i > 0});
    for (int i = 0; i <= 240; ++i) {
        const double Swing = 25 * std::sin(i * Pi / 60);
        Clip.push_back({std::fabs(Swing) + 4, Swing >= 0 ? 90.0 : -90.0, 2 * std::sin(i * 0.05), i > 0});
    }
    double WorstArm = 0, WorstShoulder = 0, WorstMirror = 0, WorstRatio = 0, Lowest = 1e9, Highest = -1e9;
    FVector LastLine[2], LastArm[2];
    for (size_t f = 0; f < Clip.size(); ++f) {
        FQuat ChestTurn;
        FComponentSpacePoseContext Context(Body.Bones);
        Context.Pose.SetLocals(Body.Locals(Clip[f].Elevation, Clip[f].Plane, Clip[f].Sway, ChestTurn));
        FTransform Animated[2], AnimatedClavicle[2];
        for (int Side = 0; Side < 2; ++Side) {
            Animated[Side] = Context.Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(UpperArms[Side]));
            AnimatedClavicle[Side] = Context.Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(Clavicles[Side]));
        }
        TArray<FBoneTransform> Out;
        Node.EvaluateSkeletalControl_AnyThread(Context, Out);
        CHECK(Out.Num() == 4);
        Apply(Context.Pose, Out);
        FVector Line[2];
        for (int Side = 0; Side < 2; ++Side) {
            const FTransform &Clavicle = Context.Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(Clavicles[Side]));
            const FTransform &UpperArm = Context.Pose.GetComponentSpaceTransform(FCompactPoseBoneIndex(UpperArms[Side]));
            WorstArm = std::max(WorstArm, Angle(UpperArm.GetRotation(), Animated[Side].GetRotation()));
            // The clavicle turns about its origin: the SC joint stays, the shoulder keeps its distance.
            WorstShoulder = std::max(WorstShoulder, Length(Clavicle.GetTranslation() - AnimatedClavicle[Side].GetTranslation()));
            WorstShoulder = std::max(WorstShoulder,
                                     std::fabs(Length(UpperArm.GetTranslation() - Clavicle.GetTranslation()) -
                                               Length(Animated[Side].GetTranslation() - AnimatedClavicle[Side].GetTranslation())));
            Line[Side] = ChestTurn.Inverse().RotateVector(UpperArm.GetTranslation() - Clavicle.GetTranslation());
            const FVector Arm = Mannequin::Direction(Clip[f].Elevation, Clip[f].Plane, Side);
            if (Clip[f].Continues) {
                const double ArmStep = Angle(LastArm[Side], Arm) * 180 / Pi;
                const double LineStep = Angle(LastLine[Side], Line[Side]) * 180 / Pi;
                CHECK(LineStep <= 0.7 * ArmStep + 0.05);
                if (ArmStep > 0.1) WorstRatio = std::max(WorstRatio, LineStep / ArmStep);
            }
            LastLine[Side] = Line[Side];
            LastArm[Side] = Arm;
        }
        WorstMirror = std::max(WorstMirror, Angle(Line[0], FVector(-Line[1].X, Line[1].Y, Line[1].Z)));
        if (f <= 120) {
            const double Rise = std::asin(Normal(Line[0]).Z) * 180 / Pi;
            Lowest = std::min(Lowest, Rise);
            Highest = std::max(Highest, Rise);
        }
    }
    CHECK(WorstArm < 1e-4);
    CHECK(WorstShoulder < 1e-3);
    CHECK(WorstMirror < 1e-4);
    CHECK(Highest - Lowest > 10);
    std::printf("anim node: %zu frames, upper arms within %.1e rad of the animation, SC joint and shoulder distance within %.1e cm, "
                "left mirrors right within %.1e rad, clavicle rises %.1f deg arm down to overhead, steps <= %.2f x the arm's\n",
                Clip.size(), WorstArm, WorstShoulder, WorstMirror, Highest - Lowest, WorstRatio);

    // Alpha 0 on a side: no transform for it; the other side still moves.
    Node.RightAlpha = 0.0f;
    {
        FQuat ChestTurn;
        FComponentSpacePoseContext Context(Body.Bones);
        Context.Pose.SetLocals(Body.Locals(140, 20, 1, ChestTurn));
        TArray<FBoneTransform> Out;
        Node.EvaluateSkeletalControl_AnyThread(Context, Out);
        CHECK(Out.Num() == 2);
        for (FBoneTransform &T : Out) CHECK(T.BoneIndex.GetInt() == ClavicleL || T.BoneIndex.GetInt() == UpperArmL);
    }

    // Refused frames (a NaN in the animation): no transform for that side, one warning for a run of them.
    Node.RightAlpha = 1.0f;
    {
        const int Before = GStubLogMessages;
        for (int Frame = 0; Frame < 4; ++Frame) {
            FQuat ChestTurn;
            std::vector<FTransform> Locals = Body.Locals(100, 30, 0, ChestTurn);
            if (Frame != 2) Locals[UpperArmR].SetRotation(FQuat(std::nan(""), 0, 0, 1));
            FComponentSpacePoseContext Context(Body.Bones);
            Context.Pose.SetLocals(Locals);
            TArray<FBoneTransform> Out;
            Node.EvaluateSkeletalControl_AnyThread(Context, Out);
            bool RightWritten = false;
            for (FBoneTransform &T : Out) RightWritten |= T.BoneIndex.GetInt() == ClavicleR || T.BoneIndex.GetInt() == UpperArmR;
            CHECK(RightWritten == (Frame == 2) && Out.Num() == (Frame == 2 ? 4 : 2));
            if (Frame == 1) CHECK(GStubLogMessages == Before + 1);
        }
        // Refused in frames 0-1, good in 2, refused again in 3: two warnings.
        CHECK(GStubLogMessages == Before + 2);
    }

    // A missing bone: that side has no rig; with no side, the node does not evaluate.
    FAnimNode_ShoulderIk Partial = MakeNode();
    Partial.LeftLowerArm = FBoneReference("no_such_bone");
    Partial.InitializeBoneReferencesForTest(Body.Bones);
    CHECK(Partial.HasRig(0) && !Partial.HasRig(1));
    FAnimNode_ShoulderIk None = MakeNode();
    None.Chest = FBoneReference("no_such_bone");
    None.InitializeBoneReferencesForTest(Body.Bones);
    CHECK(!None.IsValidToEvaluate(nullptr, Body.Bones));

    // Out of the box on a mannequin: the arms' default names, no chest named (the clavicles' parent):
    // the same bones as a node with every bone set.
    {
        FAnimNode_ShoulderIk Defaults;
        Defaults.InitializeBoneReferencesForTest(Body.Bones);
        CHECK(Defaults.HasRig(0) && Defaults.HasRig(1) && Defaults.IsValidToEvaluate(nullptr, Body.Bones));
        FAnimNode_ShoulderIk Explicit = MakeNode();
        Explicit.InitializeBoneReferencesForTest(Body.Bones);
        bool Same = true;
        for (double Elevation : {10.0, 70.0, 130.0}) {
            FQuat ChestTurn;
            const std::vector<FTransform> Locals = Body.Locals(Elevation, 40, 2, ChestTurn);
            TArray<FBoneTransform> Out[2];
            FAnimNode_ShoulderIk *Nodes[2] = {&Defaults, &Explicit};
            for (int K = 0; K < 2; ++K) {
                FComponentSpacePoseContext Context(Body.Bones);
                Context.Pose.SetLocals(Locals);
                Nodes[K]->EvaluateSkeletalControl_AnyThread(Context, Out[K]);
            }
            Same &= Out[0].Num() == 4 && Out[1].Num() == 4;
            for (int32 I = 0; Same && I < Out[0].Num(); ++I) {
                const FQuat A = Out[0][I].Transform.GetRotation(), B = Out[1][I].Transform.GetRotation();
                Same &= Out[0][I].BoneIndex.GetInt() == Out[1][I].BoneIndex.GetInt() && A.X == B.X && A.Y == B.Y &&
                        A.Z == B.Z && A.W == B.W;
            }
        }
        CHECK(Same);
    }

    // The editor node.
    UAnimGraphNode_ShoulderIk GraphNode;
    CHECK(GraphNode.GetNodeTitle(ENodeTitleType::FullTitle).ToString() == "Shoulder IK");
    CHECK(!GraphNode.GetTooltipText().ToString().empty());
    IModuleInterface *Editor = CreateModule_ShoulderIkEditor();
    CHECK(Editor != nullptr);
    delete Editor;

    Module->ShutdownModule();
    CHECK(!FShoulderIkModule::IsLibraryReady());
    // Shut down: the shared solvers are freed, none is built, a node gets no rig; rigs built before still answer.
    CHECK(FShoulderIkModule::SharedSolver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT) == nullptr);
    FAnimNode_ShoulderIk Late = MakeNode();
    Late.InitializeBoneReferencesForTest(Body.Bones);
    CHECK(!Late.HasRig(0) && !Late.HasRig(1));
    {
        FComponentSpacePoseContext Context(Body.Bones);
        Context.Pose.SetLocals(Body.Bones.RefPose);
        TArray<FBoneTransform> Out;
        Node.RightAlpha = 1.0f;
        Node.EvaluateSkeletalControl_AnyThread(Context, Out);
        CHECK(Out.Num() == 4);
    }
    delete Module;
    std::printf("anim node: %d checks, %d failed\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
