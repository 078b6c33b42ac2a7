// SPDX-License-Identifier: MIT OR Apache-2.0
#include "AnimGraphNode_ShoulderIk.h"

#include "Modules/ModuleManager.h"

#define LOCTEXT_NAMESPACE "ShoulderIk"

FText UAnimGraphNode_ShoulderIk::GetControllerDescription() const
{
    return LOCTEXT("ShoulderIk", "Shoulder IK");
}

FText UAnimGraphNode_ShoulderIk::GetNodeTitle(ENodeTitleType::Type /*TitleType*/) const
{
    return GetControllerDescription();
}

FText UAnimGraphNode_ShoulderIk::GetTooltipText() const
{
    return LOCTEXT("ShoulderIkTooltip",
                   "Moves the clavicles with the arms as measured shoulders do (shoulder-ik); the upper arms keep the animation's orientation. "
                   "Place it after the animation and before hand IK (for reaching arms, once more after it, before a second hand IK). "
                   "Its bones default to the UE mannequins'; an empty Chest is the clavicles' parent.");
}

#undef LOCTEXT_NAMESPACE

IMPLEMENT_MODULE(FDefaultModuleImpl, ShoulderIkEditor)
