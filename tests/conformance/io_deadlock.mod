MODULE IoDeadlockArea
    PROC main()
        TPWrite "waiting for di2";
        WaitDI di2, 1;
    ENDPROC
ENDMODULE
