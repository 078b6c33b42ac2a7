/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// The AnimGraph node that wraps FAnimNode_ShoulderIk ("Shoulder IK" under
// Skeletal Control).
#pragma once

#include "CoreMinimal.h"
#include "AnimGraphNode_SkeletalControlBase.h"
#include "AnimNode_ShoulderIk.h"
#include "AnimGraphNode_ShoulderIk.generated.h"

UCLASS()
class SHOULDERIKEDITOR_API UAnimGraphNode_ShoulderIk : public UAnimGraphNode_SkeletalControlBase
{
    GENERATED_BODY()

public:
    UPROPERTY(EditAnywhere, Category = "Settings")
    FAnimNode_ShoulderIk Node;

    virtual FText GetNodeTitle(ENodeTitleType::Type TitleType) const override;
    virtual FText GetTooltipText() const override;

protected:
    virtual FText GetControllerDescription() const override;
    virtual const FAnimNode_SkeletalControlBase* GetNode() const override { return &Node; }
};
