// SPDX-License-Identifier: MIT OR Apache-2.0
// After the plugin README's FShoulderIkSolver snippet, at the end of main:
// it answered, and its chain points the humerus (-z in Unreal's thorax
// axes, down) along the direction it asked for.
{
    FShoulderIkPose Check;
    if (!Solver.EvaluateDirection(FVector(0.3, 0.2, -0.9), Check)) return 3;
    const FQuat Chain = Check.Sternoclavicular * Check.Acromioclavicular * Check.Glenohumeral;
    const FVector Axis = Chain.RotateVector(FVector(0.0, 0.0, -1.0));
    const FVector Asked = FVector(0.3, 0.2, -0.9) * (1.0 / std::sqrt(0.94));
    const double Off = std::fabs(Axis.X - Asked.X) + std::fabs(Axis.Y - Asked.Y) + std::fabs(Axis.Z - Asked.Z);
    std::printf("unreal snippet: the humerus within %.1e of the direction asked\n", Off);
    if (!(Off < 1e-5)) return 4;
}
