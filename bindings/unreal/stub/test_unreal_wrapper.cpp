// SPDX-License-Identifier: MIT OR Apache-2.0
// Runs the Unreal wrapper against the stub types: poses come back in
// Unreal's axes (x forward, y right, z up), arm mode takes Unreal directions.
#include "ShoulderIkSolver.h"

#include <cmath>
#include <cstdio>

static int checks = 0, failures = 0;
#define CHECK(c)                                                                   \
    do {                                                                           \
        ++checks;                                                                  \
        if (!(c)) {                                                                \
            ++failures;                                                            \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #c); \
        }                                                                          \
    } while (0)

int main() {
    FShoulderIkSolver Solver;
    CHECK(Solver.IsValid());
    FShoulderIkPose Pose;
    CHECK(Solver.Evaluate(90.0f, 40.0f, Pose));
    // The golden GH at scapular 90 in ISB, (-0.3938, -0.3938, 0.2582, 0.7894), in Unreal
    // axes (x, y, z) <- (x, z, y) of ISB, vector part negated for the change of handedness.
    CHECK(std::fabs(Pose.Glenohumeral.X - 0.3938) < 1e-4);
    CHECK(std::fabs(Pose.Glenohumeral.Y + 0.2582) < 1e-4);
    CHECK(std::fabs(Pose.Glenohumeral.Z - 0.3938) < 1e-4);
    CHECK(std::fabs(Pose.Glenohumeral.W - 0.7894) < 1e-4);

    // Arm forward in Unreal axes: the chain's humerus (its axis is -z, down, in Unreal
    // terms of the ISB -y) points forward.
    CHECK(Solver.EvaluateDirection(FVector(1.0, 0.0, 0.0), Pose));
    const FQuat Chain = Pose.Sternoclavicular * Pose.Acromioclavicular * Pose.Glenohumeral;
    const FVector Axis = Chain.RotateVector(FVector(0.0, 0.0, -1.0));
    CHECK(std::fabs(Axis.X - 1.0) < 1e-5 && std::fabs(Axis.Y) < 1e-5 && std::fabs(Axis.Z) < 1e-5);

    // The same humerus orientation through EvaluateArm gives the same chain.
    FShoulderIkPose Again;
    CHECK(Solver.EvaluateArm(Chain, Again));
    const FQuat Chain2 = Again.Sternoclavicular * Again.Acromioclavicular * Again.Glenohumeral;
    CHECK(std::fabs(std::fabs(Chain.X * Chain2.X + Chain.Y * Chain2.Y + Chain.Z * Chain2.Z + Chain.W * Chain2.W) - 1.0) < 1e-5);

    // Failures return false and leave a message.
    CHECK(!Solver.Evaluate(NAN, 40.0f, Pose));
    CHECK(!FShoulderIkSolver::LastError().IsEmpty());
    FShoulderIkSolver Moved(std::move(Solver));
    CHECK(Moved.IsValid() && !Solver.IsValid());
    CHECK(!Solver.Evaluate(60.0f, 10.0f, Pose));  // a moved-from solver is NULL: a status, no crash

    std::printf("unreal_wrapper: %d checks, %d failed\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
