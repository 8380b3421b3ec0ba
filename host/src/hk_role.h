/* hk_role.h - stage roles: the stable name of the slot a stage fills in a pipeline, so that
 * experiments and `run --stage` can swap the stage and keep the names of its metrics. */
#ifndef HK_ROLE_H
#define HK_ROLE_H

#include "hk_core.h"

/* The role of stage i: its label when the pipeline gives one (a label other than the id),
 * else its kind when no other stage of the pipeline has that kind or that label, else its id.
 * malloc'd. An unknown stage id falls back to the id's part before the first dot as the kind. */
char *hk_stage_role(const hk_pipeline *pl, const hk_registry *reg, size_t i);

/* The stage that `name` names: a role, a label or an id of the pipeline (the first match in
 * that order), or -1. roles[] holds every stage's role. */
long hk_role_find(const hk_pipeline *pl, char *const *roles, const char *name);

/* Replaces the id of the stage that `name` names (hk_role_find) by new_id, labels it with its
 * role so its metrics keep their name, and drops the options new_id does not declare (listed
 * in *dropped, malloc'd, "" when none). 0, or -1 with a malloc'd message in *err: an unknown
 * stage name or id, each with a suggestion. */
int hk_pipeline_swap_stage(hk_pipeline *pl, const hk_registry *reg, const char *name,
                           const char *new_id, char **dropped, char **err);

#endif
