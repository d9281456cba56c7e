MODULE SignalsDeadlockArea
    ! A WaitAI that nothing can end: the pressure reaches 2.5 bar at 0.5 s and no later stimulus,
    ! interrupt or other task raises it above 3, so the task ends with a deadlock error.
    PROC main()
        WaitAI aiPressure, \GT, 2;
        TPWrite "above 2 at " \Num:=AInput(aiPressure);
        WaitAI aiPressure, \GT, 3;
        TPWrite "not reached";
    ENDPROC
ENDMODULE
