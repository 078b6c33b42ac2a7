/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// Stand-in for the editor's skeletal-control graph node base. Not Unreal's code. Tests only.
#pragma once

#include "BoneControllers/AnimNode_SkeletalControlBase.h"
#include "CoreMinimal.h"

namespace ENodeTitleType {
enum Type { FullTitle, ListView };
}

class UAnimGraphNode_SkeletalControlBase {
public:
    virtual ~UAnimGraphNode_SkeletalControlBase() = default;
    virtual FText GetNodeTitle(ENodeTitleType::Type) const { return FText(); }
    virtual FText GetTooltipText() const { return FText(); }

protected:
    virtual FText GetControllerDescription() const { return FText(); }
    virtual const FAnimNode_SkeletalControlBase *GetNode() const { return nullptr; }
};
