/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// A minimal stand-in for the few Unreal Engine types the wrapper uses, so that
// ShoulderIkSolver.cpp compiles and runs here without the engine. Not Unreal's
// code: just enough of FQuat, FVector, FString and UE_LOG, with the same names
// and the same conventions (FQuat(X, Y, Z, W), Hamilton products).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

using int32 = std::int32_t;
using TCHAR = char;
#define TEXT(x) x
#define UTF8_TO_TCHAR(x) (x)
#define SHOULDERIK_API
#define DEFINE_LOG_CATEGORY_STATIC(Name, Default, Compile) [[maybe_unused]] static const char *Name = #Name
#define UE_LOG(Category, Verbosity, Format, ...) std::fprintf(stderr, "%s %s: " Format "\n", Category, #Verbosity, ##__VA_ARGS__)

struct FVector {
    double X = 0, Y = 0, Z = 0;
    FVector() = default;
    FVector(double InX, double InY, double InZ) : X(InX), Y(InY), Z(InZ) {}
};

struct FQuat {
    double X = 0, Y = 0, Z = 0, W = 1;
    FQuat() = default;
    FQuat(double InX, double InY, double InZ, double InW) : X(InX), Y(InY), Z(InZ), W(InW) {}
    FQuat operator*(const FQuat &B) const {
        return FQuat(W * B.X + X * B.W + Y * B.Z - Z * B.Y, W * B.Y - X * B.Z + Y * B.W + Z * B.X,
                     W * B.Z + X * B.Y - Y * B.X + Z * B.W, W * B.W - X * B.X - Y * B.Y - Z * B.Z);
    }
    FVector RotateVector(const FVector &V) const {
        const FVector T(2 * (Y * V.Z - Z * V.Y), 2 * (Z * V.X - X * V.Z), 2 * (X * V.Y - Y * V.X));
        return FVector(V.X + W * T.X + (Y * T.Z - Z * T.Y), V.Y + W * T.Y + (Z * T.X - X * T.Z),
                       V.Z + W * T.Z + (X * T.Y - Y * T.X));
    }
};

class FString {
public:
    FString() = default;
    explicit FString(const TCHAR *Text) : Data(Text ? Text : "") {}
    const TCHAR *operator*() const { return Data.c_str(); }
    bool IsEmpty() const { return Data.empty(); }

private:
    std::string Data;
};
