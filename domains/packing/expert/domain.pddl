; Box Packing, hand-written expert model (the STAMP baseline of the LAMP paper).
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   gripper_can_1  the open hand is at a top grasp pose of the can     gripper_can_2  the hand holds the can
;   table_can_1    the can stands on the table                          box_can_1      the can stands in the box
;   t1_t2_0        in none of the pair's regions
;   free_gripper_can_k  region k of the hand has room for a can (free_gripper_can_2: the hand is empty)
(define (domain packing_expert)
 (:requirements :strips :typing)
 (:types gripper table box can)
 (:predicates
  (gripper_can_0 ?g - gripper ?c - can) (gripper_can_1 ?g - gripper ?c - can) (gripper_can_2 ?g - gripper ?c - can)
  (table_can_0 ?t - table ?c - can) (table_can_1 ?t - table ?c - can)
  (box_can_0 ?b - box ?c - can) (box_can_1 ?b - box ?c - can)
  (free_gripper_can_1 ?g - gripper) (free_gripper_can_2 ?g - gripper))

 ; the empty hand moves to a top grasp of a can standing on the table
 (:action approach
  :parameters (?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_0 ?g ?c) (free_gripper_can_1 ?g) (free_gripper_can_2 ?g) (table_can_1 ?t ?c))
  :effect (and (gripper_can_1 ?g ?c) (not (gripper_can_0 ?g ?c)) (not (free_gripper_can_1 ?g))))

 ; close the fingers
 (:action grasp
  :parameters (?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g) (table_can_1 ?t ?c))
  :effect (and (gripper_can_2 ?g ?c) (free_gripper_can_1 ?g)
               (not (gripper_can_1 ?g ?c)) (not (free_gripper_can_2 ?g))))

 ; carry the held can off the table
 (:action lift
  :parameters (?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_2 ?g ?c) (table_can_1 ?t ?c))
  :effect (and (table_can_0 ?t ?c) (not (table_can_1 ?t ?c))))

 ; lower the held can into the box
 (:action place
  :parameters (?g - gripper ?c - can ?t - table ?b - box)
  :precondition (and (gripper_can_2 ?g ?c) (table_can_0 ?t ?c) (box_can_0 ?b ?c))
  :effect (and (box_can_1 ?b ?c) (not (box_can_0 ?b ?c))))

 ; open the fingers
 (:action release
  :parameters (?g - gripper ?c - can ?b - box)
  :precondition (and (gripper_can_2 ?g ?c) (box_can_1 ?b ?c))
  :effect (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g)
               (not (gripper_can_2 ?g ?c)) (not (free_gripper_can_1 ?g))))

 ; move the open hand away from the released can
 (:action retreat
  :parameters (?g - gripper ?c - can ?b - box)
  :precondition (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g) (box_can_1 ?b ?c))
  :effect (and (gripper_can_0 ?g ?c) (free_gripper_can_1 ?g) (not (gripper_can_1 ?g ?c))))
)
