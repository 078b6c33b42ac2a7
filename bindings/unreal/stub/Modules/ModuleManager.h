/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// Stand-in for Unreal's module interface. Not Unreal's code. Tests only.
#pragma once

class IModuleInterface {
public:
    virtual ~IModuleInterface() = default;
    virtual void StartupModule() {}
    virtual void ShutdownModule() {}
};
class FDefaultModuleImpl : public IModuleInterface {};

/** Each module names its class; here a function returns a new instance of it. */
#define IMPLEMENT_MODULE(ModuleClass, ModuleName) \
    IModuleInterface *CreateModule_##ModuleName() { return new ModuleClass(); }
