// SPDX-License-Identifier: MIT OR Apache-2.0
#include "ShoulderIkModule.h"

#include "shoulder_ik.h"

#if PLATFORM_WINDOWS
#include "HAL/PlatformProcess.h"
#include "Interfaces/IPluginManager.h"
#include "Misc/Paths.h"
#endif

DEFINE_LOG_CATEGORY_STATIC(LogShoulderIkModule, Log, All);

#include <mutex>

namespace
{
bool GLibraryReady = false;

/** The shared solvers, by interpolation and side, and the lock they are built under. */
std::mutex GSolversLock;
SikSolver* GSolvers[3][2] = {};
}

void FShoulderIkModule::StartupModule()
{
#if PLATFORM_WINDOWS
    // The rules stage shoulder_ik.dll next to the module's binaries; a
    // packaged game finds it next to its executable.
    const TSharedPtr<IPlugin> Plugin = IPluginManager::Get().FindPlugin(TEXT("ShoulderIk"));
    const FString Candidates[] = {
        Plugin.IsValid() ? FPaths::Combine(Plugin->GetBaseDir(), TEXT("Binaries/Win64/shoulder_ik.dll")) : FString(),
        FString(TEXT("shoulder_ik.dll")),
    };
    for (const FString& Candidate : Candidates)
    {
        if (!Candidate.IsEmpty() && (LibraryHandle = FPlatformProcess::GetDllHandle(*Candidate)) != nullptr)
        {
            break;
        }
    }
    if (LibraryHandle == nullptr)
    {
        UE_LOG(LogShoulderIkModule, Error, TEXT("shoulder-ik: shoulder_ik.dll not found; the Shoulder IK node stays inactive"));
        return;
    }
#endif
    // The ABI: the same 0.minor before 1.0, the same major from 1.0 on.
    const uint32_t Version = sik_version();
    const uint32_t Major = Version >> 16, Minor = (Version >> 8) & 0xff;
    GLibraryReady = Major == SIK_VERSION_MAJOR && (Major != 0 || Minor == SIK_VERSION_MINOR);
    if (!GLibraryReady)
    {
        UE_LOG(LogShoulderIkModule, Error, TEXT("shoulder-ik: the loaded library %u.%u is not the ABI this plugin was built for (%d.%d)"),
               Major, Minor, SIK_VERSION_MAJOR, SIK_VERSION_MINOR);
    }
}

void FShoulderIkModule::ShutdownModule()
{
    {
        // Before the library goes: the rigs built on them keep their own references.
        std::lock_guard<std::mutex> Lock(GSolversLock);
        for (auto& BySide : GSolvers)
        {
            for (SikSolver*& Solver : BySide)
            {
                // Only solvers the library made: without them it may not be
                // loaded (a delay-loaded DLL that was not found fails on its
                // first call).
                if (Solver != nullptr)
                {
                    sik_solver_free(Solver);
                    Solver = nullptr;
                }
            }
        }
        GLibraryReady = false;
    }
#if PLATFORM_WINDOWS
    if (LibraryHandle != nullptr)
    {
        FPlatformProcess::FreeDllHandle(LibraryHandle);
        LibraryHandle = nullptr;
    }
#endif
}

bool FShoulderIkModule::IsLibraryReady() { return GLibraryReady; }

const SikSolver* FShoulderIkModule::SharedSolver(uint32 Interpolation, uint32 Side)
{
    if (Interpolation >= 3 || Side >= 2)
    {
        return nullptr;
    }
    std::lock_guard<std::mutex> Lock(GSolversLock);
    SikSolver*& Solver = GSolvers[Interpolation][Side];
    if (Solver == nullptr && GLibraryReady)
    {
        SikOptions Options = sik_options_default();
        Options.interpolation = Interpolation;
        Options.side = Side;
        sik_solver_new(&Options, &Solver);  // written only on success: nullptr otherwise
    }
    return Solver;
}

IMPLEMENT_MODULE(FShoulderIkModule, ShoulderIk)
