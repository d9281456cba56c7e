%%%
  VERSION:1
  LANGUAGE:ENGLISH
%%%

MODULE PickAndPlace
    ! A pick-and-place cycle: approach and retract above the pick and place positions, gripper I/O,
    ! a part-type dependent place position and an error handler for a missing part.
    PERS tooldata tGripper := [TRUE, [[0, 0, 120], [1, 0, 0, 0]], [1.2, [0, 0, 60], [1, 0, 0, 0], 0, 0, 0]];
    TASK PERS wobjdata wTable := [FALSE, TRUE, "", [[300, -150, 0], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    CONST robtarget pPick := [[0, 0, 20], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pPlaceA := [[100, 150, 20], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pPlaceB := [[0, 250, 20], [0, 0, 1, 0], [0, -1, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget jHome := [[0, 0, 0, 0, 90, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST num approach_mm := 100;
    VAR num nCycles := 0;
    VAR num nPartType := 1;
    CONST errnum ERR_NO_PART := 1;

    PROC main()
        MoveAbsJ jHome, v1000, fine, tool0;
        WHILE nCycles < 10 DO
            PickPart;
            PlacePart nPartType;
            Incr nCycles;
            nPartType := nCycles MOD 2 + 1;
        ENDWHILE
        MoveAbsJ jHome, v1000, fine, tool0;
        TPWrite "Cycles done: " \Num:=nCycles;
    ENDPROC

    PROC PickPart()
        MoveJ Offs(pPick, 0, 0, approach_mm), v1000, z50, tGripper \WObj:=wTable;
        MoveL pPick, v200, fine, tGripper \WObj:=wTable;
        IF DInput(diPartPresent) = 0 RAISE ERR_NO_PART;
        SetDO doGripClose, 1;
        WaitTime 0.3;
        MoveL Offs(pPick, 0, 0, approach_mm), v500 \V:=800, z10, tGripper \WObj:=wTable;
    ERROR
        IF ERRNO = ERR_NO_PART THEN
            TPWrite "No part at the pick position, skipping";
            MoveL Offs(pPick, 0, 0, approach_mm), v200, fine, tGripper \WObj:=wTable;
            RETURN;
        ENDIF
        RAISE;
    ENDPROC

    PROC PlacePart(num type)
        VAR robtarget pTarget;
        TEST type
        CASE 1:
            pTarget := pPlaceA;
        CASE 2:
            pTarget := pPlaceB;
        DEFAULT:
            TPWrite "Unknown part type " + NumToStr(type, 0);
            RETURN;
        ENDTEST
        MoveJ Offs(pTarget, 0, 0, approach_mm), v1000, z50, tGripper \WObj:=wTable;
        MoveL pTarget, v200, fine, tGripper \WObj:=wTable;
        SetDO doGripClose, 0;
        WaitTime 0.2;
        MoveL Offs(pTarget, 0, 0, approach_mm), v500, z10, tGripper \WObj:=wTable;
    ENDPROC
ENDMODULE
