MODULE ModulesSyntaxArea
    ! A module with a syntax error that no ERROR handler takes: the task stops with the
    ! parser's message at the line and column in the module file.
    VAR iodev f;

    PROC main()
        Open "HOME:/bad.mod", f \Write;
        Write f, "MODULE Bad";
        Write f, "    PROC p()";
        Write f, "        WHILE TRUE";
        Write f, "    ENDPROC";
        Write f, "ENDMODULE";
        Close f;
        Load "HOME:/bad.mod";
        TPWrite "not reached";
    ENDPROC
ENDMODULE
