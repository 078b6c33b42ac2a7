/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// The ShoulderIk runtime module: on Windows it loads shoulder_ik.dll (delay-
// loaded by the rules) from the plugin's binaries before anything calls it;
// on Linux the loader has found libshoulder_ik.so.0.2 already.
#pragma once

#include "CoreMinimal.h"
#include "Modules/ModuleManager.h"

struct SikSolver;

class FShoulderIkModule : public IModuleInterface
{
public:
    virtual void StartupModule() override;
    virtual void ShutdownModule() override;

    /** Whether the library is loaded and its ABI is the one this plugin was built for. */
    static bool IsLibraryReady();

    /**
     * The solver of an interpolation and side (SIK_INTERPOLATION_*, SIK_SIDE_*)
     * that every node shares. Building a solver fits its fast paths (tens of
     * milliseconds); a node builds its rigs (microseconds, each keeping its own
     * reference to the solver's data) whenever its bones are initialised, which
     * every LOD change repeats. Built on first use, under a lock (any thread),
     * freed when the module shuts down. nullptr when the library is not ready,
     * for values out of range, or when the library refuses the options (its
     * message then in sik_last_error_message on this thread).
     */
    static const SikSolver* SharedSolver(uint32 Interpolation, uint32 Side);

private:
    void* LibraryHandle = nullptr;
};
