/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// A minimal stand-in for the Unreal Engine types the plugin's sources use, so
// that they compile and run here without the engine. Not Unreal's code: the
// same names and conventions (FQuat(X, Y, Z, W), Hamilton products, FTransform
// A * B applying A first, then B), and just enough of each. The reflection
// macros expand to nothing. Tests only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using int32 = std::int32_t;
using uint8 = std::uint8_t;
using uint32 = std::uint32_t;
using TCHAR = char;
#define TEXT(x) x
#define UTF8_TO_TCHAR(x) (x)
#define SHOULDERIK_API
#define SHOULDERIKEDITOR_API
#define PLATFORM_WINDOWS 0
#define UENUM(...)
#define USTRUCT(...)
#define UCLASS(...)
#define UPROPERTY(...)
#define GENERATED_BODY()
#define DEFINE_LOG_CATEGORY_STATIC(Name, Default, Compile) [[maybe_unused]] static const char *Name = #Name
/** How many messages UE_LOG has written (the tests count warnings). */
inline int GStubLogMessages = 0;
#define UE_LOG(Category, Verbosity, Format, ...) \
    (++GStubLogMessages, std::fprintf(stderr, "%s %s: " Format "\n", Category, #Verbosity, ##__VA_ARGS__))

struct FVector {
    double X = 0, Y = 0, Z = 0;
    FVector() = default;
    FVector(double InX, double InY, double InZ) : X(InX), Y(InY), Z(InZ) {}
    FVector operator+(const FVector &B) const { return FVector(X + B.X, Y + B.Y, Z + B.Z); }
    FVector operator-(const FVector &B) const { return FVector(X - B.X, Y - B.Y, Z - B.Z); }
    FVector operator*(double S) const { return FVector(X * S, Y * S, Z * S); }
};

struct FQuat {
    double X = 0, Y = 0, Z = 0, W = 1;
    FQuat() = default;
    FQuat(double InX, double InY, double InZ, double InW) : X(InX), Y(InY), Z(InZ), W(InW) {}
    static const FQuat Identity;
    FQuat operator*(const FQuat &B) const {
        return FQuat(W * B.X + X * B.W + Y * B.Z - Z * B.Y, W * B.Y - X * B.Z + Y * B.W + Z * B.X,
                     W * B.Z + X * B.Y - Y * B.X + Z * B.W, W * B.W - X * B.X - Y * B.Y - Z * B.Z);
    }
    FQuat Inverse() const { return FQuat(-X, -Y, -Z, W); }
    FVector RotateVector(const FVector &V) const {
        const FVector T(2 * (Y * V.Z - Z * V.Y), 2 * (Z * V.X - X * V.Z), 2 * (X * V.Y - Y * V.X));
        return FVector(V.X + W * T.X + (Y * T.Z - Z * T.Y), V.Y + W * T.Y + (Z * T.X - X * T.Z),
                       V.Z + W * T.Z + (X * T.Y - Y * T.X));
    }
};
inline const FQuat FQuat::Identity = FQuat(0, 0, 0, 1);

/** Rotation, translation, scale; A * B is A first, then B (a child's local times its parent's). No scale math. */
struct FTransform {
    FQuat Rotation;
    FVector Translation;
    FVector Scale3D = FVector(1, 1, 1);
    FTransform() = default;
    FTransform(const FQuat &R, const FVector &T, const FVector &S = FVector(1, 1, 1)) : Rotation(R), Translation(T), Scale3D(S) {}
    const FQuat &GetRotation() const { return Rotation; }
    const FVector &GetTranslation() const { return Translation; }
    const FVector &GetScale3D() const { return Scale3D; }
    void SetRotation(const FQuat &R) { Rotation = R; }
    FTransform operator*(const FTransform &Parent) const {
        return FTransform(Parent.Rotation * Rotation, Parent.Translation + Parent.Rotation.RotateVector(Translation), Scale3D);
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

class FName {
public:
    FName() = default;
    FName(const char *Text) : Data(Text) {}
    bool operator==(const FName &B) const { return Data == B.Data; }
    bool IsNone() const { return Data.empty() || Data == "None"; }
    const std::string &ToString() const { return Data; }

private:
    std::string Data;
};

class FText {
public:
    FText() = default;
    explicit FText(const char *Text) : Data(Text) {}
    const std::string &ToString() const { return Data; }

private:
    std::string Data;
};
#define LOCTEXT(Key, Text) FText(Text)

template <typename T>
class TArray {
public:
    void Add(const T &Item) { Items.push_back(Item); }
    int32 Num() const { return static_cast<int32>(Items.size()); }
    T &operator[](int32 Index) { return Items[Index]; }
    const T &operator[](int32 Index) const { return Items[Index]; }
    void Reset() { Items.clear(); }
    template <typename Less>
    void Sort(Less Predicate) { std::sort(Items.begin(), Items.end(), Predicate); }
    typename std::vector<T>::iterator begin() { return Items.begin(); }
    typename std::vector<T>::iterator end() { return Items.end(); }

private:
    std::vector<T> Items;
};

template <typename T>
class TSharedPtr {
public:
    TSharedPtr() = default;
    explicit TSharedPtr(std::shared_ptr<T> P) : Ptr(std::move(P)) {}
    bool IsValid() const { return Ptr != nullptr; }
    T *operator->() const { return Ptr.get(); }
    T &operator*() const { return *Ptr; }

private:
    std::shared_ptr<T> Ptr;
};
template <typename T, typename... Args>
TSharedPtr<T> MakeShared(Args &&...Arguments) {
    return TSharedPtr<T>(std::make_shared<T>(std::forward<Args>(Arguments)...));
}
