"""A small hand-made typed domain (a gripper, cans, surfaces) shared by the PDDL tests."""
from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable

GRIPPER, CAN, SURFACE = Type("gripper"), Type("can"), Type("surface")
HOLDING = Predicate("holding", (GRIPPER, CAN))
ON = Predicate("on", (CAN, SURFACE))
EMPTY = Predicate("hand-empty", (GRIPPER,))
G, C, S, FROM, TO = (Variable("g", GRIPPER), Variable("c", CAN), Variable("s", SURFACE), Variable("from", SURFACE),
                     Variable("to", SURFACE))
PICK = LiftedOperator("pick", (G, C, S), {EMPTY(G), ON(C, S)}, {HOLDING(G, C)}, {EMPTY(G), ON(C, S)})
MOVE = LiftedOperator("move", (G, C, FROM, TO), {EMPTY(G), ON(C, FROM)}, {ON(C, TO)}, {ON(C, FROM)},
                      negative_preconditions={ON(C, TO)})
DOMAIN = Domain("cans", (GRIPPER, CAN, SURFACE), (HOLDING, ON, EMPTY), (PICK, MOVE))
G1, C1, C2, S1, S2 = (Object("g1", GRIPPER), Object("c1", CAN), Object("c2", CAN), Object("s1", SURFACE),
                      Object("s2", SURFACE))
PROBLEM = Problem("two-cans", DOMAIN, (G1, C1, C2, S1, S2), {EMPTY(G1), ON(C1, S1), ON(C2, S1)},
                  {HOLDING(G1, C1), ON(C2, S2)})
