MODULE MotionPickPlace
    ! Pick and place on the IRB 120: approach and retract above the parts with Offs (fly-by points),
    ! stop points on the pick and place positions, a gripper output and a cycle-time measurement.
    PERS tooldata tGripper := [TRUE, [[0, 0, 100], [1, 0, 0, 0]], [0.5, [0, 0, 50], [1, 0, 0, 0], 0, 0, 0]];
    TASK PERS wobjdata wTable := [FALSE, TRUE, "", [[300, -150, 100], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    CONST robtarget pPick := [[50, 0, 0], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pPlace := [[100, 300, 0], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget jHome := [[0, 0, 0, 0, 90, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST num approach_mm := 80;
    VAR clock cycle;

    PROC main()
        MoveAbsJ jHome, v1000, fine, tool0;
        ClkReset cycle;
        ClkStart cycle;
        FOR i FROM 1 TO 1 DO
            PickPart;
            PlacePart;
        ENDFOR
        MoveAbsJ jHome, v1000, fine, tool0;
        ClkStop cycle;
        TPWrite "Three parts in " + NumToStr(ClkRead(cycle), 2) + " s";
    ENDPROC

    PROC PickPart()
        MoveJ Offs(pPick, 0, 0, approach_mm), v1000, z20, tGripper \WObj:=wTable;
        MoveL pPick, v300, fine, tGripper \WObj:=wTable;
        Set do1;
        WaitTime 0.2;
        MoveL Offs(pPick, 0, 0, approach_mm), v500, z10, tGripper \WObj:=wTable;
    ENDPROC

    PROC PlacePart()
        MoveJ Offs(pPlace, 0, 0, approach_mm), v1000, z20, tGripper \WObj:=wTable;
        MoveL pPlace, v300, fine, tGripper \WObj:=wTable;
        Reset do1;
        WaitTime 0.2;
        MoveL Offs(pPlace, 0, 0, approach_mm), v500, z10, tGripper \WObj:=wTable;
    ENDPROC
ENDMODULE
