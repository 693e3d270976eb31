; Dinner Table, hand-written expert model (the STAMP baseline of the LAMP paper).
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_bowl_1, base_glass_1  the object stands on the side table in reach in front of the base
;   base_loc_1                 a goal location (marker) is in reach in front of the base
;   base_gripper_1             the arm is tucked; base_gripper_2 / _3: the glass / bowl carry pose
;   gripper_bowl_1, gripper_glass_1  the open hand at a grasp; gripper_*_2: the hand holds it
;   loc_bowl_1, loc_glass_1    the object stands at the goal location (the task's goal)
;   t1_t2_0                    in none of the pair's regions
;   free_gripper_t_k           region k of the hand has room for a t (free_gripper_t_2: holds no t)
; The robot drives tucked (empty-handed) or in a carry pose (holding). A drive takes every other
; object and goal location out of reach (forall/when); where one stays in reach after all (a
; neighbour on the side table), the solver sees it in the refined state and replans from there.
(define (domain dinner_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table bowl glass loc)
 (:predicates
  (base_bowl_0 ?b - base ?o - bowl) (base_bowl_1 ?b - base ?o - bowl)
  (base_glass_0 ?b - base ?o - glass) (base_glass_1 ?b - base ?o - glass)
  (base_loc_0 ?b - base ?l - loc) (base_loc_1 ?b - base ?l - loc)
  (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper)
  (base_gripper_2 ?b - base ?g - gripper) (base_gripper_3 ?b - base ?g - gripper)
  (gripper_bowl_0 ?g - gripper ?o - bowl) (gripper_bowl_1 ?g - gripper ?o - bowl) (gripper_bowl_2 ?g - gripper ?o - bowl)
  (gripper_glass_0 ?g - gripper ?o - glass) (gripper_glass_1 ?g - gripper ?o - glass) (gripper_glass_2 ?g - gripper ?o - glass)
  (loc_bowl_0 ?l - loc ?o - bowl) (loc_bowl_1 ?l - loc ?o - bowl)
  (loc_glass_0 ?l - loc ?o - glass) (loc_glass_1 ?l - loc ?o - glass)
  (free_gripper_bowl_1 ?g - gripper) (free_gripper_bowl_2 ?g - gripper)
  (free_gripper_glass_1 ?g - gripper) (free_gripper_glass_2 ?g - gripper))

 ; drive, tucked and empty-handed, until a bowl on the side table is in reach
 (:action drive_to_bowl
  :parameters (?b - base ?g - gripper ?o - bowl)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_bowl_2 ?g) (free_gripper_glass_2 ?g) (base_bowl_0 ?b ?o))
  :effect (and (base_bowl_1 ?b ?o) (not (base_bowl_0 ?b ?o))
   (forall (?x - bowl) (when (and (base_bowl_1 ?b ?x) (not (= ?x ?o))) (and (not (base_bowl_1 ?b ?x)) (base_bowl_0 ?b ?x))))
   (forall (?x - glass) (when (and (base_glass_1 ?b ?x)) (and (not (base_glass_1 ?b ?x)) (base_glass_0 ?b ?x))))
   (forall (?x - loc) (when (and (base_loc_1 ?b ?x)) (and (not (base_loc_1 ?b ?x)) (base_loc_0 ?b ?x))))))

 ; the open hand goes to a grasp of the bowl in reach
 (:action approach_bowl
  :parameters (?b - base ?g - gripper ?o - bowl)
  :precondition (and (base_bowl_1 ?b ?o) (gripper_bowl_0 ?g ?o) (free_gripper_bowl_1 ?g)
                     (free_gripper_bowl_2 ?g) (free_gripper_glass_2 ?g))
  :effect (and (gripper_bowl_1 ?g ?o) (base_gripper_0 ?b ?g)
               (not (gripper_bowl_0 ?g ?o)) (not (free_gripper_bowl_1 ?g)) (not (base_gripper_1 ?b ?g))))

 ; close the hand on the bowl
 (:action grasp_bowl
  :parameters (?g - gripper ?o - bowl)
  :precondition (and (gripper_bowl_1 ?g ?o) (free_gripper_bowl_2 ?g))
  :effect (and (gripper_bowl_2 ?g ?o) (free_gripper_bowl_1 ?g)
               (not (gripper_bowl_1 ?g ?o)) (not (free_gripper_bowl_2 ?g))))

 ; lift the held bowl off the side table into its carry pose
 (:action carry_bowl
  :parameters (?b - base ?g - gripper ?o - bowl)
  :precondition (and (gripper_bowl_2 ?g ?o) (base_bowl_1 ?b ?o) (base_gripper_0 ?b ?g))
  :effect (and (base_gripper_3 ?b ?g) (base_bowl_0 ?b ?o) (not (base_gripper_0 ?b ?g)) (not (base_bowl_1 ?b ?o))))

 ; drive, carrying the bowl, until its goal location is in reach
 (:action drive_to_goal_bowl
  :parameters (?b - base ?g - gripper ?o - bowl ?l - loc)
  :precondition (and (gripper_bowl_2 ?g ?o) (base_gripper_3 ?b ?g) (base_loc_0 ?b ?l) (loc_bowl_0 ?l ?o))
  :effect (and (base_loc_1 ?b ?l) (not (base_loc_0 ?b ?l))
   (forall (?x - bowl) (when (and (base_bowl_1 ?b ?x) (not (= ?x ?o))) (and (not (base_bowl_1 ?b ?x)) (base_bowl_0 ?b ?x))))
   (forall (?x - glass) (when (and (base_glass_1 ?b ?x)) (and (not (base_glass_1 ?b ?x)) (base_glass_0 ?b ?x))))
   (forall (?x - loc) (when (and (base_loc_1 ?b ?x) (not (= ?x ?l))) (and (not (base_loc_1 ?b ?x)) (base_loc_0 ?b ?x))))))

 ; put the held bowl down at a goal location in reach
 (:action place_bowl
  :parameters (?b - base ?g - gripper ?o - bowl ?l - loc)
  :precondition (and (gripper_bowl_2 ?g ?o) (base_gripper_3 ?b ?g) (base_loc_1 ?b ?l) (loc_bowl_0 ?l ?o))
  :effect (and (loc_bowl_1 ?l ?o) (base_gripper_0 ?b ?g) (not (loc_bowl_0 ?l ?o)) (not (base_gripper_3 ?b ?g))))

 ; open the hand: the bowl stands at its goal location
 (:action release_bowl
  :parameters (?g - gripper ?o - bowl ?l - loc)
  :precondition (and (gripper_bowl_2 ?g ?o) (loc_bowl_1 ?l ?o))
  :effect (and (gripper_bowl_1 ?g ?o) (free_gripper_bowl_2 ?g) (not (gripper_bowl_2 ?g ?o)) (not (free_gripper_bowl_1 ?g))))

 ; take the open hand off the released bowl and tuck the arm
 (:action retreat_bowl
  :parameters (?b - base ?g - gripper ?o - bowl)
  :precondition (and (gripper_bowl_1 ?g ?o) (free_gripper_bowl_2 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_bowl_0 ?g ?o) (free_gripper_bowl_1 ?g) (base_gripper_1 ?b ?g)
               (not (gripper_bowl_1 ?g ?o)) (not (base_gripper_0 ?b ?g))))

 ; drive, tucked and empty-handed, until a glass on the side table is in reach
 (:action drive_to_glass
  :parameters (?b - base ?g - gripper ?o - glass)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_bowl_2 ?g) (free_gripper_glass_2 ?g) (base_glass_0 ?b ?o))
  :effect (and (base_glass_1 ?b ?o) (not (base_glass_0 ?b ?o))
   (forall (?x - bowl) (when (and (base_bowl_1 ?b ?x)) (and (not (base_bowl_1 ?b ?x)) (base_bowl_0 ?b ?x))))
   (forall (?x - glass) (when (and (base_glass_1 ?b ?x) (not (= ?x ?o))) (and (not (base_glass_1 ?b ?x)) (base_glass_0 ?b ?x))))
   (forall (?x - loc) (when (and (base_loc_1 ?b ?x)) (and (not (base_loc_1 ?b ?x)) (base_loc_0 ?b ?x))))))

 ; the open hand goes to a grasp of the glass in reach
 (:action approach_glass
  :parameters (?b - base ?g - gripper ?o - glass)
  :precondition (and (base_glass_1 ?b ?o) (gripper_glass_0 ?g ?o) (free_gripper_glass_1 ?g)
                     (free_gripper_bowl_2 ?g) (free_gripper_glass_2 ?g))
  :effect (and (gripper_glass_1 ?g ?o) (base_gripper_0 ?b ?g)
               (not (gripper_glass_0 ?g ?o)) (not (free_gripper_glass_1 ?g)) (not (base_gripper_1 ?b ?g))))

 ; close the hand on the glass
 (:action grasp_glass
  :parameters (?g - gripper ?o - glass)
  :precondition (and (gripper_glass_1 ?g ?o) (free_gripper_glass_2 ?g))
  :effect (and (gripper_glass_2 ?g ?o) (free_gripper_glass_1 ?g)
               (not (gripper_glass_1 ?g ?o)) (not (free_gripper_glass_2 ?g))))

 ; lift the held glass off the side table into its carry pose
 (:action carry_glass
  :parameters (?b - base ?g - gripper ?o - glass)
  :precondition (and (gripper_glass_2 ?g ?o) (base_glass_1 ?b ?o) (base_gripper_0 ?b ?g))
  :effect (and (base_gripper_2 ?b ?g) (base_glass_0 ?b ?o) (not (base_gripper_0 ?b ?g)) (not (base_glass_1 ?b ?o))))

 ; drive, carrying the glass, until its goal location is in reach
 (:action drive_to_goal_glass
  :parameters (?b - base ?g - gripper ?o - glass ?l - loc)
  :precondition (and (gripper_glass_2 ?g ?o) (base_gripper_2 ?b ?g) (base_loc_0 ?b ?l) (loc_glass_0 ?l ?o))
  :effect (and (base_loc_1 ?b ?l) (not (base_loc_0 ?b ?l))
   (forall (?x - bowl) (when (and (base_bowl_1 ?b ?x)) (and (not (base_bowl_1 ?b ?x)) (base_bowl_0 ?b ?x))))
   (forall (?x - glass) (when (and (base_glass_1 ?b ?x) (not (= ?x ?o))) (and (not (base_glass_1 ?b ?x)) (base_glass_0 ?b ?x))))
   (forall (?x - loc) (when (and (base_loc_1 ?b ?x) (not (= ?x ?l))) (and (not (base_loc_1 ?b ?x)) (base_loc_0 ?b ?x))))))

 ; put the held glass down at a goal location in reach
 (:action place_glass
  :parameters (?b - base ?g - gripper ?o - glass ?l - loc)
  :precondition (and (gripper_glass_2 ?g ?o) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?l) (loc_glass_0 ?l ?o))
  :effect (and (loc_glass_1 ?l ?o) (base_gripper_0 ?b ?g) (not (loc_glass_0 ?l ?o)) (not (base_gripper_2 ?b ?g))))

 ; open the hand: the glass stands at its goal location
 (:action release_glass
  :parameters (?g - gripper ?o - glass ?l - loc)
  :precondition (and (gripper_glass_2 ?g ?o) (loc_glass_1 ?l ?o))
  :effect (and (gripper_glass_1 ?g ?o) (free_gripper_glass_2 ?g) (not (gripper_glass_2 ?g ?o)) (not (free_gripper_glass_1 ?g))))

 ; take the open hand off the released glass and tuck the arm
 (:action retreat_glass
  :parameters (?b - base ?g - gripper ?o - glass)
  :precondition (and (gripper_glass_1 ?g ?o) (free_gripper_glass_2 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_glass_0 ?g ?o) (free_gripper_glass_1 ?g) (base_gripper_1 ?b ?g)
               (not (gripper_glass_1 ?g ?o)) (not (base_gripper_0 ?b ?g))))
)
