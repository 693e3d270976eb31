; The relational Keva expert model of lamp_pddl before 2026-12-23 (pis built by plank-plank
; relations: a cross plank on two legs names both), kept as a test fixture: the refiner tests of
; tests/solve (goal poses relative to a symmetric reference, regrasp look-ahead, placements on
; every side of a symmetric body) need relations between two movable bodies, which the slot
; model in domains/keva/expert no longer has.
; Keva planks, hand-written expert model (the STAMP baseline of the LAMP paper): pis, pis on
; the cross planks of pis, and pis standing side by side, built from planks lying on the table.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   gripper_plank_1/2  the open hand at / the hand holding a face grasp (from above a lying plank)
;   gripper_plank_3/4  the open hand at / the hand holding a top grasp (over a standing plank's end)
;   table_plank_1    the plank lies flat on the table (the supply)
;   table_plank_2    the plank stands on end on the table in the build area (a ground leg)
;   table_plank_3    the plank stands on end in the staging band (on its way to be a leg)
;   loc_plank_1      the plank stands at the goal marker (the structure's first slot, a leg)
;   loc_plank_2..6   a leg at another slot of the 0.1 m grid about the marker: the marker pi's other
;                    leg (2), the legs of the pi beside it on the marker's -y (3, 4) or +y side (5, 6)
;   plank_plank_1    a leg and the cross plank on its top end
;   plank_plank_2    a leg on the middle of a cross plank, across it
;   plank_plank_3    a leg on one end of a cross plank (a pi on a pi)
;   t1_t2_0          in none of the pair's regions (table_plank_0: off the table, higher up)
;   free_gripper_plank_k  region k of the hand has room for a plank (2 and 4: the hand is empty)
; A cross plank goes from the supply to its place in one motion (no "lift" step, so it cannot be
; let go in mid-air or placed twice). A leg is stood on end in the staging band, let go, taken
; again from the top and carried to its place (a hand holding a leg from the side would reach
; into the neighbouring pi). A plank is "in the structure" once placed and let go (table_plank_2
; or table_plank_0, and gripper_plank_0); only such planks are references for the next one.
; Each placement says every relation the plank gets to planks already standing, so the order is
; the planner's choice. A plank equals itself turned over, but the fold keeps the world vertical,
; so a leg standing on a cross (plank_plank_3) and the cross on a leg (plank_plank_1) differ; a
; leg placed on a cross also deletes table_plank_2 (it does not stand on the table).
(define (domain keva_expert)
 (:requirements :strips :typing)
 (:types gripper table loc plank)
 (:predicates
  (gripper_plank_0 ?g - gripper ?p - plank) (gripper_plank_1 ?g - gripper ?p - plank) (gripper_plank_2 ?g - gripper ?p - plank)
  (gripper_plank_3 ?g - gripper ?p - plank) (gripper_plank_4 ?g - gripper ?p - plank)
  (table_plank_0 ?t - table ?p - plank) (table_plank_1 ?t - table ?p - plank) (table_plank_2 ?t - table ?p - plank)
  (table_plank_3 ?t - table ?p - plank)
  (loc_plank_0 ?m - loc ?p - plank) (loc_plank_1 ?m - loc ?p - plank) (loc_plank_2 ?m - loc ?p - plank)
  (loc_plank_3 ?m - loc ?p - plank) (loc_plank_4 ?m - loc ?p - plank) (loc_plank_5 ?m - loc ?p - plank)
  (loc_plank_6 ?m - loc ?p - plank)
  (plank_plank_0 ?a - plank ?b - plank) (plank_plank_1 ?a - plank ?b - plank) (plank_plank_2 ?a - plank ?b - plank)
  (plank_plank_3 ?a - plank ?b - plank)
  (free_gripper_plank_1 ?g - gripper) (free_gripper_plank_2 ?g - gripper) (free_gripper_plank_3 ?g - gripper)
  (free_gripper_plank_4 ?g - gripper))

 ; the empty hand moves to a face grasp of a plank lying on the table
 (:action approach_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g)
                     (free_gripper_plank_4 ?g) (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_1 ?g ?p) (not (gripper_plank_0 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; close the fingers
 (:action grasp_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_2 ?g ?p) (free_gripper_plank_1 ?g)
               (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_2 ?g))))

 ; carry it from the supply and stand it on end in the staging band
 (:action stand_in_staging
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p))
  :effect (and (table_plank_3 ?t ?p) (not (table_plank_1 ?t ?p))))

 ; carry it from the supply and lay it across the legs at marker slots 1 and 2
 (:action cross_on_slots_12
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc ?l1 - plank ?l2 - plank)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_1 ?m ?l1) (loc_plank_2 ?m ?l2)
                     (gripper_plank_0 ?g ?l1) (gripper_plank_0 ?g ?l2) (plank_plank_0 ?l1 ?p) (plank_plank_0 ?l2 ?p))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_1 ?l1 ?p) (plank_plank_1 ?l2 ?p)
               (not (table_plank_1 ?t ?p)) (not (plank_plank_0 ?l1 ?p)) (not (plank_plank_0 ?l2 ?p))))

 ; carry it from the supply and lay it across the legs at marker slots 3 and 4
 (:action cross_on_slots_34
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc ?l1 - plank ?l2 - plank)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_3 ?m ?l1) (loc_plank_4 ?m ?l2)
                     (gripper_plank_0 ?g ?l1) (gripper_plank_0 ?g ?l2) (plank_plank_0 ?l1 ?p) (plank_plank_0 ?l2 ?p))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_1 ?l1 ?p) (plank_plank_1 ?l2 ?p)
               (not (table_plank_1 ?t ?p)) (not (plank_plank_0 ?l1 ?p)) (not (plank_plank_0 ?l2 ?p))))

 ; carry it from the supply and lay it across the legs at marker slots 5 and 6
 (:action cross_on_slots_56
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc ?l1 - plank ?l2 - plank)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_5 ?m ?l1) (loc_plank_6 ?m ?l2)
                     (gripper_plank_0 ?g ?l1) (gripper_plank_0 ?g ?l2) (plank_plank_0 ?l1 ?p) (plank_plank_0 ?l2 ?p))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_1 ?l1 ?p) (plank_plank_1 ?l2 ?p)
               (not (table_plank_1 ?t ?p)) (not (plank_plank_0 ?l1 ?p)) (not (plank_plank_0 ?l2 ?p))))

 ; ... or across two legs standing higher up
 (:action cross_on_high_legs
  :parameters (?g - gripper ?p - plank ?t - table ?l1 - plank ?l2 - plank)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p)
                     (table_plank_0 ?t ?l1) (gripper_plank_0 ?g ?l1) (table_plank_0 ?t ?l2) (gripper_plank_0 ?g ?l2)
                     (plank_plank_0 ?l1 ?p) (plank_plank_0 ?l2 ?p))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_1 ?l1 ?p) (plank_plank_1 ?l2 ?p)
               (not (table_plank_1 ?t ?p)) (not (plank_plank_0 ?l1 ?p)) (not (plank_plank_0 ?l2 ?p))))

 ; open the fingers (the plank stands in the staging band)
 (:action release_staged
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (not (gripper_plank_2 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; open the fingers (the cross plank lies on its legs)
 (:action release_cross
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (not (gripper_plank_2 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; move the open hand away from a face grasp
 (:action retreat_face
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p))))

 ; the empty hand moves over the upper end of a plank standing in the staging band
 (:action approach_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g)
                     (free_gripper_plank_4 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_3 ?g ?p) (not (gripper_plank_0 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; close the fingers
 (:action grasp_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_4 ?g ?p) (free_gripper_plank_3 ?g)
               (not (gripper_plank_3 ?g ?p)) (not (free_gripper_plank_4 ?g))))

 ; carry the leg from the staging band and stand it at the goal marker
 (:action leg_at_slot_1
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_1 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it as the other leg of the marker's pi
 (:action leg_at_slot_2
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_2 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it as the first leg of the pi on the marker's -y side
 (:action leg_at_slot_3
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_3 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it as that pi's other leg
 (:action leg_at_slot_4
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_4 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it as the first leg of the pi on the marker's +y side
 (:action leg_at_slot_5
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_5 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it as that pi's other leg
 (:action leg_at_slot_6
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_2 ?t ?p) (loc_plank_6 ?m ?p) (not (table_plank_3 ?t ?p)) (not (loc_plank_0 ?m ?p))))

 ; carry the leg from the staging band and stand it on one end of a cross plank lying on legs (a pi on a pi)
 (:action leg_on_cross_end
  :parameters (?g - gripper ?p - plank ?t - table ?c - plank ?l - plank)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (table_plank_0 ?t ?c) (gripper_plank_0 ?g ?c)
                     (plank_plank_1 ?l ?c) (plank_plank_0 ?p ?c))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_3 ?p ?c)
               (not (table_plank_3 ?t ?p)) (not (table_plank_2 ?t ?p)) (not (plank_plank_0 ?p ?c))))

 ; ... or on the middle of a cross plank, across it (a pi on two pis), once both lower pis have
 ; their cross planks (the hand laying the second one would hit a leg already standing on the first)
 (:action leg_across_cross
  :parameters (?g - gripper ?p - plank ?t - table ?c - plank ?c2 - plank)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (table_plank_0 ?t ?c) (gripper_plank_0 ?g ?c)
                     (table_plank_0 ?t ?c2) (gripper_plank_0 ?g ?c2) (plank_plank_0 ?p ?c))
  :effect (and (table_plank_0 ?t ?p) (plank_plank_2 ?p ?c)
               (not (table_plank_3 ?t ?p)) (not (table_plank_2 ?t ?p)) (not (plank_plank_0 ?p ?c))))

 ; open the fingers (the leg stands on the table)
 (:action release_leg_on_table
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_2 ?t ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g) (not (gripper_plank_4 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; open the fingers (the leg stands on a cross plank)
 (:action release_leg_high
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g) (not (gripper_plank_4 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; move the open hand away from a top grasp
 (:action retreat_top
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_3 ?g) (not (gripper_plank_3 ?g ?p))))
)
