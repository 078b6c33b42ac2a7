/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// The ShoulderIk runtime module: on Windows it loads shoulder_ik.dll (delay-
// loaded by the rules) from the plugin's binaries before anything calls it;
// on Linux the loader has found libshoulder_ik.so.0.2 already.
#pragma once

#include "CoreMinimal.h"
#include "Modules/ModuleManager.h"

class FShoulderIkModule : public IModuleInterface
{
public:
    virtual void StartupModule() override;
    virtual void ShutdownModule() override;

    /** Whether the library is loaded and its ABI is the one this plugin was built for. */
    static bool IsLibraryReady();

private:
    void* LibraryHandle = nullptr;
};
