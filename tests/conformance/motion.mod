MODULE MotionArea
    CONST robtarget p1 := [[374,0,630],[0.707107,0,0.707107,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
    PROC main()
        TPWrite "before the move";
        MoveL p1, v100, fine, tool0;
    ENDPROC
ENDMODULE
