MODULE ModulesEraseOwnArea
    ! EraseModule of one of the program's own modules is not supported: the task stops with a
    ! message naming it.
    PROC main()
        TPWrite "before";
        EraseModule "ModulesEraseOwnArea";
        TPWrite "not reached";
    ENDPROC
ENDMODULE
